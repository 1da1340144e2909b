<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 93_free_circles_2d_intervals: 2-D: free-drawn spheres and cylinders across the plane whose radius is not a multiple of dp (4.49, 7.000000000000001, 3.4, 2.51 dp), one cylinder drawn towards -y -->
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
<pointmin x="-0.3" y="0" z="-0.1" />
<pointmax x="0.4" y="0" z="0.3" />
</definition>
<commands>
<mainlist>
<setdrawmode mode="full" />
<setmkfluid mk="0" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.3" y="-0.1" z="0.2" />
<size x="0.05" y="0.2" z="0.05" />
</drawbox>
<setfrdrawmode auto="true" />
<setmkbound mk="0" />
<drawsphere radius="0.0449">
<point x="0" y="0" z="0" />
</drawsphere>
<setmkbound mk="1" />
<drawsphere radius="0.07">
<point x="0.15" y="0" z="0" />
</drawsphere>
<setmkbound mk="2" />
<drawcylinder radius="0.034">
<point x="-0.15" y="-0.1" z="0.1" />
<point x="-0.15" y="0.1" z="0.1" />
</drawcylinder>
<setmkbound mk="3" />
<drawcylinder radius="0.0251">
<point x="0.05" y="0.1" z="0.2" />
<point x="0.05" y="-0.1" z="0.2" />
</drawcylinder>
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
