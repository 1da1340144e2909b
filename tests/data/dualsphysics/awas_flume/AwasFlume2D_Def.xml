<?xml version="1.0" encoding="UTF-8" ?>
<!-- A short 2-D piston flume with AWAS: depth 0.3 m, H = 0.05 m, T = 1 s, a reflecting wall at x = 1.5 m. -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <hswl value="0" auto="true" units_comment="metres (m)" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02" units_comment="metres (m)">
                <pointmin x="-0.5" y="0" z="-0.5" />
                <pointmax x="2" y="0" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.08" y="-1" z="0.02" />
                        <size x="0.08" y="2" z="0.44" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.24" y="-1" z="-0.06" />
                        <size x="1.8" y="2" z="0.06" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.5" y="-1" z="0" />
                        <size x="0.06" y="2" z="0.46" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <fillbox x="1" y="0" z="0.15">
                        <modefill>void</modefill>
                        <point x="0" y="-1" z="0" />
                        <size x="1.5" y="2" z="0.31" />
                    </fillbox>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <wavepaddles>
                <piston>
                    <mkbound value="1" />
                    <start value="0" />
                    <duration value="0" />
                    <depth value="0.3" />
                    <pistondir x="1" y="0" z="0" />
                    <waveorder value="1" />
                    <waveheight value="0.05" />
                    <waveperiod value="1" />
                    <gainstroke value="1" />
                    <phase value="0" />
                    <ramp value="0.5" />
                    <savemotion periods="3" periodsteps="50" xpos="1" zpos="-0.15" />
                    <awas_zsurf>
                        <startawas value="0.6" />
                        <swl value="0.3" />
                        <elevation value="2" />
                        <gaugex value="0.1" />
                        <gaugey value="0" />
                        <gaugezmin value="0.15" />
                        <gaugezmax value="0.45" />
                        <gaugedp value="0.25" />
                        <savedata value="3" />
                        <limitace value="2" />
                        <correction coefstroke="1.8" coefperiod="1" powerfunc="3" />
                    </awas_zsurf>
                </piston>
            </wavepaddles>
            </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" />
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoBoundFactor" value="0" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtAllParticles" value="0" />
            <parameter key="TimeMax" value="2" />
            <parameter key="TimeOut" value="0.1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
        </parameters>
    </execution>
</case>
