<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 91_free_cylinder_axes: free-drawn cylinders along +x, -x, +y, -y, +z and -z (rings from +z for +x and +y, +x for +z, mirrored when drawn towards -y or -z) and a flat extrusion of 1836 particles (3-D; its flat axis keyed by two threads) -->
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
<pointmin x="-0.4" y="-0.3" z="-0.1" />
<pointmax x="0.5" y="0.4" z="0.4" />
</definition>
<commands>
<mainlist>
<setdrawmode mode="full" />
<setmkfluid mk="0" />
<drawbox>
<boxfill>solid</boxfill>
<point x="0.4" y="0.3" z="0.3" />
<size x="0.05" y="0.05" z="0.05" />
</drawbox>
<setfrdrawmode auto="true" />
<setmkbound mk="0" />
<drawextrude closed="false">
<point x="-0.3" y="-0.2" z="0.0" />
<point x="0.2" y="-0.2" z="0.0" />
<extrude x="0" y="0.35" z="0" />
</drawextrude>
<setmkbound mk="1" />
<drawcylinder radius="0.03">
<point x="-0.3" y="0.25" z="0.2" />
<point x="-0.2" y="0.25" z="0.2" />
</drawcylinder>
<setmkbound mk="2" />
<drawcylinder radius="0.03">
<point x="-0.05" y="0.25" z="0.2" />
<point x="-0.15" y="0.25" z="0.2" />
</drawcylinder>
<setmkbound mk="3" />
<drawcylinder radius="0.03">
<point x="0.0" y="0.2" z="0.2" />
<point x="0.0" y="0.3" z="0.2" />
</drawcylinder>
<setmkbound mk="4" />
<drawcylinder radius="0.03">
<point x="0.1" y="0.3" z="0.2" />
<point x="0.1" y="0.2" z="0.2" />
</drawcylinder>
<setmkbound mk="5" />
<drawcylinder radius="0.03">
<point x="0.2" y="0.25" z="0.15" />
<point x="0.2" y="0.25" z="0.25" />
</drawcylinder>
<setmkbound mk="6" />
<drawcylinder radius="0.03">
<point x="0.3" y="0.25" z="0.25" />
<point x="0.3" y="0.25" z="0.15" />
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
