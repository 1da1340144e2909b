<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 97_free_points: drawpoints and drawpoint in free draw mode over a fluid box: each point drawn on its own (a later point 0.47 dp from an earlier one of the same list removes it), the fluid nodes near them emptied -->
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
<pointmin x="-0.2" y="-0.2" z="-0.2" />
<pointmax x="0.2" y="0.2" z="0.2" />
</definition>
<commands>
<mainlist>
<setdrawmode mode="full" />
<setmkfluid mk="0" />
<drawbox>
<boxfill>solid</boxfill>
<point x="-0.1" y="-0.1" z="-0.1" />
<size x="0.2" y="0.2" z="0.15" />
</drawbox>
<setfrdrawmode auto="true" />
<setmkbound mk="0" />
<drawpoints>
<point x="-0.03814" y="-0.03224" z="0.05028" />
<point x="-0.06529" y="0.01602" z="0.03657" />
<point x="-0.04994" y="-0.07118" z="-0.03600" />
<point x="0.02519" y="0.00996" z="-0.05599" />
<point x="-0.01078" y="0.02709" z="-0.01235" />
<point x="0.05534" y="0.02260" z="0.08346" />
<point x="0.02131" y="0.07479" z="0.02929" />
<point x="-0.01734" y="-0.05004" z="-0.02465" />
<point x="0.00177" y="0.06259" z="0.04409" />
<point x="-0.02910" y="0.06787" z="-0.00465" />
<point x="0.03100" y="-0.06285" z="-0.06327" />
<point x="-0.04769" y="0.06151" z="0.02877" />
<point x="0.05588" y="0.02311" z="-0.01495" />
<point x="0.00265" y="0.01495" z="0.05794" />
<point x="-0.00989" y="0.06276" z="0.01819" />
<point x="0.05270" y="-0.00031" z="0.03080" />
<point x="-0.02576" y="0.00365" z="-0.04540" />
<point x="-0.06389" y="-0.07382" z="0.03231" />
<point x="-0.00697" y="0.06364" z="0.05363" />
<point x="-0.01838" y="0.07579" z="0.01473" />
<point x="0.04254" y="-0.01485" z="-0.04861" />
<point x="-0.05252" y="-0.05101" z="0.01661" />
<point x="-0.06198" y="-0.07681" z="0.05328" />
<point x="-0.06409" y="-0.00791" z="-0.00184" />
<point x="0.01924" y="0.00064" z="0.06997" />
<point x="0.04006" y="0.01191" z="0.01876" />
<point x="0.00105" y="0.07436" z="-0.04374" />
<point x="0.03024" y="0.00882" z="-0.07328" />
<point x="-0.03262" y="0.06835" z="0.04553" />
<point x="-0.07795" y="-0.03254" z="-0.07843" />
<point x="0.05239" y="-0.06234" z="-0.07081" />
<point x="0.05185" y="0.01940" z="0.08354" />
</drawpoints>
<drawpoint x="0.03400" y="-0.06285" z="-0.06327" />
<setmkbound mk="1" />
<drawpoint x="0.0123" y="0.0456" z="0.0789" />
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
