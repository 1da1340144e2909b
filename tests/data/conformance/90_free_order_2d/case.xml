<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 90_free_order_2d: free draw mode idp order in a 2-D case: a circle of 1329 particles (keyed by two threads), cylinders drawn towards -y and +y in one mk, vertical extrusions of 6 to 9 particles, a closed polygon -->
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
<pointmax x="1.0" y="0" z="0.5" />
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
<drawsphere radius="0.2">
<point x="0" y="0" z="0" />
</drawsphere>
<setmkbound mk="1" />
<drawcylinder radius="0.05">
<point x="0.35" y="0.1" z="0.1" />
<point x="0.35" y="-0.1" z="0.1" />
</drawcylinder>
<drawcylinder radius="0.04">
<point x="0.35" y="-0.1" z="-0.1" />
<point x="0.35" y="0.1" z="-0.1" />
</drawcylinder>
<setmkbound mk="2" />
<drawextrude closed="false">
<point x="0.5" y="-0.1" z="-0.2" />
<point x="0.5" y="-0.1" z="-0.15" />
<extrude x="0" y="0.2" z="0" />
</drawextrude>
<setmkbound mk="3" />
<drawextrude closed="false">
<point x="0.55" y="-0.1" z="-0.2" />
<point x="0.55" y="-0.1" z="-0.14" />
<extrude x="0" y="0.2" z="0" />
</drawextrude>
<setmkbound mk="4" />
<drawextrude closed="false">
<point x="0.6" y="-0.1" z="-0.2" />
<point x="0.6" y="-0.1" z="-0.13" />
<extrude x="0" y="0.2" z="0" />
</drawextrude>
<setmkbound mk="5" />
<drawextrude closed="false">
<point x="0.65" y="-0.1" z="-0.2" />
<point x="0.65" y="-0.1" z="-0.12" />
<extrude x="0" y="0.2" z="0" />
</drawextrude>
<setmkbound mk="6" />
<drawextrude closed="true">
<point x="0.5" y="-0.1" z="0.0" />
<point x="0.61" y="-0.1" z="0.0" />
<point x="0.61" y="-0.1" z="0.07" />
<point x="0.5" y="-0.1" z="0.1" />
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
