<?xml version="1.0" encoding="UTF-8" ?>
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0.1" auto="false" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02">
                <pointmin x="-1" y="-1" z="-1" />
                <pointmax x="2" y="1" z="2.5" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.0" y="0" z="0.02" />
                        <size x="0.06" y="0.06" z="0.06" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.9" y="-0.04" z="0" />
                        <size x="0.3" y="0.16" z="0.0" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.4" />
                        <size x="0.1" y="0.04" z="0.06" />
                    </drawbox>
                    <setmkbound mk="2" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0.8" />
                        <size x="0.1" y="0.04" z="0.06" />
                    </drawbox>
                    <setmkbound mk="3" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="1.2" />
                        <size x="0.1" y="0.04" z="0.06" />
                    </drawbox>
                    <setmkbound mk="4" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="1.6" />
                        <size x="0.1" y="0.04" z="0.06" />
                    </drawbox>
                    </mainlist>
            </commands>
        </geometry>
        <motion>
            <obj>
                <begin mov="1" start="0" />
                <mvrot id="1" duration="10" anglesunits="degrees">
                    <vel ang="90" />
                    <axisp1 x="0" y="0" z="0" />
                    <axisp2 x="0" y="0" z="1" />
                </mvrot>
                <objreal ref="1">
                    <begin mov="1" start="0.05" />
                    <mvrect id="1" duration="0.1" next="2">
                        <vel x="0.3" y="0" z="0" />
                    </mvrect>
                    <mvrot id="2" duration="10" anglesunits="degrees">
                        <vel ang="-300" />
                        <axisp1 x="0.05" y="-1" z="0.43" />
                        <axisp2 x="0.05" y="1" z="0.43" />
                    </mvrot>
                </objreal>
            </obj>
            <objreal ref="2"><begin mov="1" start="0" /><mvrect id="1" duration="1"><vel x="0" y="0" z="0" /></mvrect></objreal>
            <objreal ref="3"><begin mov="1" start="0" /><mvrect id="1" duration="1"><vel x="0" y="0" z="0" /></mvrect></objreal>
            <objreal ref="4"><begin mov="1" start="0" /><mvrect id="1" duration="1"><vel x="0" y="0" z="0" /></mvrect></objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="Kernel" value="2" />
            <parameter key="DensityDT" value="0" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtAllParticles" value="0" />
            <parameter key="TimeMax" value="0.4" />
            <simulationdomain>
                <posmin x="-1" y="-1" z="-1" />
                <posmax x="2" y="1" z="2.5" />
            </simulationdomain>
            <parameter key="TimeOut" value="0.05" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
        </parameters>
    </execution>
</case>
