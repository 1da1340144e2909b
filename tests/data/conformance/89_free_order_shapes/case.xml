<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 89_free_order_shapes: free draw mode idp order of cylinders, a box and extrusions: two cylinders of one mk 0.002 dp apart in x, a box and a cylinder in one mk, a 3-D extrusion, two flat extrusions (one z for all their particles: a single slice on that axis) -->
<case>
<casedef>
<constantsdef>
<gravity x="0" y="0" z="-9.81" />
<rhop0 value="1000" />
<hswl value="0" auto="true" />
<gamma value="7" />
<speedsystem value="0" auto="true" />
<coefsound value="20" />
<speedsound value="0" auto="true" />
<coefh value="1.0" />
<cflnumber value="0.2" />
</constantsdef>
<mkconfig boundcount="240" fluidcount="9" />
<geometry>
<definition dp="0.01">
<pointmin x="-0.3" y="-0.2" z="-0.1" />
<pointmax x="0.5" y="0.3" z="0.3" />
</definition>
<commands>
<mainlist>
<setdrawmode mode="full" />
<setmkfluid mk="0" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.42" y="0.2" z="0" />
<size x="0.05" y="0.05" z="0.05" />
</drawbox>
<setfrdrawmode auto="true" />
<setmkbound mk="0" />
<drawcylinder radius="0.03">
<point x="0" y="0" z="0" />
<point x="0" y="0" z="0.1" />
</drawcylinder>
<drawcylinder radius="0.03">
<point x="2e-05" y="-0.1" z="0" />
<point x="2e-05" y="-0.1" z="0.1" />
</drawcylinder>
<drawcylinder radius="0.02">
<point x="0.1" y="0" z="0.05" />
<point x="0.2" y="0" z="0.05" />
</drawcylinder>
<setmkbound mk="1" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.3" y="0" z="0" />
<size x="0.052" y="0.031" z="0.043" />
</drawbox>
<drawcylinder radius="0.025">
<point x="0.38" y="0.05" z="0" />
<point x="0.38" y="0.05" z="0.06" />
</drawcylinder>
<setmkbound mk="2" />
<drawextrude closed="false">
<point x="-0.2" y="0.1" z="0.05" />
<point x="-0.1" y="0.13" z="0.05" />
<point x="-0.05" y="0.2" z="0.05" />
<extrude x="0" y="0" z="0.08" />
</drawextrude>
<setmkbound mk="3" />
<drawextrude closed="false">
<point x="-0.2" y="-0.1" z="0.2" />
<point x="-0.1" y="-0.1" z="0.2" />
<extrude x="0.02" y="0.1" z="0" />
</drawextrude>
<drawextrude closed="false">
<point x="-0.19997" y="-0.16" z="0.2" />
<point x="-0.13" y="-0.16" z="0.2" />
<extrude x="0" y="0.04" z="0" />
</drawextrude>
<setfrdrawmode auto="false" />
</mainlist>
</commands>
</geometry>
</casedef>
<execution>
<parameters>
<parameter key="TimeMax" value="1" />
<parameter key="TimeOut" value="0.1" />
</parameters>
</execution>
</case>
