<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 99_free_intervals_3d: free-drawn boxes (by faces and solid) and an extrusion whose sides are not multiples of dp or are 7.000000000000001 dp (0.07/0.01): free_intervals, trunc(q) and one more where they fall short (notes 24 and 27) -->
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
<pointmin x="-0.25" y="-0.25" z="-0.15" />
<pointmax x="0.35" y="0.25" z="0.25" />
</definition>
<commands>
<mainlist>
<setdrawmode mode="full" />
<setmkfluid mk="0" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.1" y="0.1" z="0.1" />
<size x="0.05" y="0.05" z="0.05" />
</drawbox>
<setfrdrawmode auto="true" />
<setmkbound mk="0" />
<drawbox>
<boxfill>all</boxfill>
<point x="-0.15" y="0.05" z="0.0" />
<size x="0.067" y="0.05" z="0.083" />
</drawbox>
<setmkbound mk="1" />
<drawextrude closed="false">
<point x="0.2" y="-0.15" z="0.02" />
<point x="0.26" y="-0.12" z="0.02" />
<extrude x="0" y="0" z="0.07" />
</drawextrude>
<setmkbound mk="2" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.0" y="-0.1" z="0.0" />
<size x="0.07" y="0.043" z="0.051" />
</drawbox>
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
