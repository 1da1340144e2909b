<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 94_free_sphere_overlap: free-drawn spheres whose radius is not a multiple of dp (4.7, 3.11, 4.49 dp), one over a fluid box under a lattice wall: rings drawn from the south, a ring removing the points of earlier rings closer than 0.75 dp (note 26) -->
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
<pointmin x="-0.15" y="-0.15" z="-0.1" />
<pointmax x="0.4" y="0.2" z="0.2" />
</definition>
<commands>
<mainlist>
<setdrawmode mode="full" />
<setmkfluid mk="0" />
<drawbox>
<boxfill>solid</boxfill>
<point x="-0.1" y="-0.1" z="-0.05" />
<size x="0.2" y="0.2" z="0.15" />
</drawbox>
<setfrdrawmode auto="true" />
<setmkbound mk="0" />
<drawsphere radius="0.047">
<point x="0.01" y="0.02" z="0.03" />
</drawsphere>
<setmkbound mk="1" />
<drawsphere radius="0.0311">
<point x="0.2" y="0.1" z="0.1" />
</drawsphere>
<drawsphere radius="0.0449">
<point x="0.3" y="0.05" z="0.12" />
</drawsphere>
<setfrdrawmode auto="false" />
<setmkbound mk="2" />
<drawbox>
<boxfill>bottom</boxfill>
<point x="-0.1" y="-0.1" z="-0.06" />
<size x="0.2" y="0.2" z="0.2" />
</drawbox>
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
