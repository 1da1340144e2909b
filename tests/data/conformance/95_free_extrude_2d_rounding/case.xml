<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 95_free_extrude_2d_rounding: 2-D free extrusions whose sections are exact or near ties of L/dp: a closed polygon with a 9 dp side along z, a 4.5 dp section along x, 7 dp and 5 dp sections along z, a bent polyline (rint rounding, half to even, per half of a section along z) -->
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
<pointmin x="-0.3" y="0" z="-0.3" />
<pointmax x="1.0" y="0" z="0.6" />
</definition>
<commands>
<mainlist>
<setdrawmode mode="full" />
<setmkfluid mk="0" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.7" y="-0.1" z="0.2" />
<size x="0.1" y="0.2" z="0.1" />
</drawbox>
<setfrdrawmode auto="true" />
<setmkbound mk="0" />
<drawextrude closed="true">
<point x="0.5" y="-0.1" z="0.0" />
<point x="0.58" y="-0.1" z="0.0" />
<point x="0.58" y="-0.1" z="0.09" />
<point x="0.5" y="-0.1" z="0.12" />
<extrude x="0" y="0.2" z="0" />
</drawextrude>
<setmkbound mk="1" />
<drawextrude closed="false">
<point x="0.0" y="-0.1" z="0.2" />
<point x="0.045" y="-0.1" z="0.2" />
<extrude x="0" y="0.2" z="0" />
</drawextrude>
<setmkbound mk="2" />
<drawextrude closed="false">
<point x="0.1" y="-0.1" z="0.5" />
<point x="0.1" y="-0.1" z="0.57" />
<extrude x="0" y="0.2" z="0" />
</drawextrude>
<setmkbound mk="3" />
<drawextrude closed="false">
<point x="0.2" y="-0.1" z="-0.2" />
<point x="0.2" y="-0.1" z="-0.15" />
<extrude x="0" y="0.2" z="0" />
</drawextrude>
<setmkbound mk="4" />
<drawextrude closed="false">
<point x="0.3" y="-0.1" z="0.0" />
<point x="0.3" y="-0.1" z="0.09" />
<point x="0.345" y="-0.1" z="0.09" />
<extrude x="0" y="0.2" z="0" />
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
