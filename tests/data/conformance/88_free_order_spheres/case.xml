<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 88_free_order_spheres: free draw mode idp order: two spheres of one mk 0.003 dp apart in x (numbered by y, slices of extent/1024 per axis), two of another mk 0.01 dp apart (numbered by x), three spheres of different radii in a third mk -->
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
<pointmin x="-0.4" y="-0.2" z="-0.1" />
<pointmax x="0.4" y="0.4" z="0.4" />
</definition>
<commands>
<mainlist>
<setdrawmode mode="full" />
<setmkfluid mk="0" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.3" y="0.3" z="0" />
<size x="0.05" y="0.05" z="0.05" />
</drawbox>
<setfrdrawmode auto="true" />
<setmkbound mk="0" />
<drawsphere radius="0.03">
<point x="0" y="0" z="0" />
</drawsphere>
<drawsphere radius="0.03">
<point x="3e-05" y="-0.1" z="0" />
</drawsphere>
<setmkbound mk="1" />
<drawsphere radius="0.03">
<point x="0.3" y="0" z="0" />
</drawsphere>
<drawsphere radius="0.03">
<point x="0.3001" y="-0.1" z="0" />
</drawsphere>
<setmkbound mk="2" />
<drawsphere radius="0.04">
<point x="-0.3" y="0.2" z="0.1" />
</drawsphere>
<drawsphere radius="0.02">
<point x="-0.25" y="0.1" z="0.1" />
</drawsphere>
<drawsphere radius="0.05">
<point x="-0.2" y="0.3" z="0.3" />
</drawsphere>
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
