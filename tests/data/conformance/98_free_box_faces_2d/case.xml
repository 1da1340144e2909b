<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 98_free_box_faces_2d: 2-D: free-drawn boxes by faces (left|top, all ^ top, right, bottom | right, all over a fluid box) and solid: the sections of the faces, their intervals and drawing order (note 27) -->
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
<pointmin x="-0.1" y="0" z="-0.1" />
<pointmax x="0.9" y="0" z="0.4" />
</definition>
<commands>
<mainlist>
<setdrawmode mode="full" />
<setmkfluid mk="0" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.6" y="-0.1" z="0.0" />
<size x="0.2" y="0.2" z="0.15" />
</drawbox>
<setfrdrawmode auto="true" />
<setmkbound mk="0" />
<drawbox>
<boxfill>left|top</boxfill>
<point x="0.0" y="-0.1" z="0.0" />
<size x="0.1" y="0.2" z="0.1" />
</drawbox>
<setmkbound mk="1" />
<drawbox>
<boxfill>all ^ top</boxfill>
<point x="0.2" y="-0.1" z="0.0" />
<size x="0.087" y="0.2" z="0.063" />
</drawbox>
<setmkbound mk="2" />
<drawbox>
<boxfill>right</boxfill>
<point x="0.4" y="-0.1" z="0.0" />
<size x="0.1" y="0.2" z="0.09" />
</drawbox>
<setmkbound mk="3" />
<drawbox>
<boxfill>bottom | right</boxfill>
<point x="0.0" y="-0.1" z="0.2" />
<size x="0.13" y="0.2" z="0.07" />
</drawbox>
<setmkbound mk="4" />
<drawbox>
<boxfill>all</boxfill>
<point x="0.62" y="-0.1" z="0.05" />
<size x="0.1" y="0.2" z="0.07" />
</drawbox>
<setmkbound mk="5" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.2" y="-0.1" z="0.2" />
<size x="0.05" y="0.2" z="0.045" />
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
