<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 92_free_cylinder_intervals: free-drawn cylinders whose radius and length are not multiples of dp (3.4 and 5.1 dp, 7.000000000000001 dp as 0.07/0.01, 4.49 and 5.51 dp, 2.51 and 7.51 dp): rings and levels trunc(q), one more where that many dp fall short -->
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
<pointmin x="-0.3" y="-0.1" z="-0.1" />
<pointmax x="0.4" y="0.4" z="0.3" />
</definition>
<commands>
<mainlist>
<setdrawmode mode="full" />
<setmkfluid mk="0" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.3" y="0.2" z="0.2" />
<size x="0.05" y="0.05" z="0.05" />
</drawbox>
<setfrdrawmode auto="true" />
<setmkbound mk="0" />
<drawcylinder radius="0.034">
<point x="0" y="0" z="0" />
<point x="0" y="0" z="0.051" />
</drawcylinder>
<setmkbound mk="1" />
<drawcylinder radius="0.07">
<point x="0.2" y="0" z="0" />
<point x="0.2" y="0" z="0.07" />
</drawcylinder>
<setmkbound mk="2" />
<drawcylinder radius="0.0449">
<point x="-0.2" y="0.1" z="0.05" />
<point x="-0.2" y="0.1551" z="0.05" />
</drawcylinder>
<setmkbound mk="3" />
<drawcylinder radius="0.0251">
<point x="0.1" y="0.25" z="0.1" />
<point x="0.1751" y="0.25" z="0.1" />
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
