<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 96_free_cylinder_oblique: free-drawn oblique cylinders (axes (1,0,1), (0.3,0.9,0.1), (0,1,-1), (-0.4,0.2,0.8), (-1,-1,-1); one of radius 3.49 dp and length 7.71 dp): where their rings start (note 26) -->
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
<pointmin x="-0.35" y="-0.2" z="-0.2" />
<pointmax x="0.5" y="0.4" z="0.4" />
</definition>
<commands>
<mainlist>
<setdrawmode mode="full" />
<setmkfluid mk="0" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.3" y="0.3" z="0.3" />
<size x="0.05" y="0.05" z="0.05" />
</drawbox>
<setfrdrawmode auto="true" />
<setmkbound mk="0" />
<drawcylinder radius="0.03">
<point x="-0.2" y="0" z="0" />
<point x="-0.129289" y="0.0" z="0.070711" />
</drawcylinder>
<setmkbound mk="1" />
<drawcylinder radius="0.03">
<point x="0" y="0" z="0" />
<point x="0.031449" y="0.094346" z="0.010483" />
</drawcylinder>
<setmkbound mk="2" />
<drawcylinder radius="0.025">
<point x="0.2" y="0" z="0.1" />
<point x="0.2" y="0.056569" z="0.043431" />
</drawcylinder>
<setmkbound mk="3" />
<drawcylinder radius="0.0349">
<point x="0.35" y="0.1" z="0" />
<point x="0.316351" y="0.116825" z="0.067298" />
</drawcylinder>
<setmkbound mk="4" />
<drawcylinder radius="0.02">
<point x="-0.1" y="0.25" z="0.2" />
<point x="-0.134641" y="0.215359" z="0.165359" />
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
