<?xml version="1.0" encoding="UTF-8" ?>
<!-- The 2-D piston flume of the wave checks: depth 0.5 m, regular waves H = 0.05 m, T = 1.5 s
     (L = 2.83 m) with a one-period ramp, a damping zone over the last 3 m (1.06 L) before the
     wall at 15.5 m, water-level gauges in pairs L/4 apart at 2, 3 and 4 L from the piston. -->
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
            <definition dp="0.04" units_comment="metres (m)">
                <pointmin x="-0.5" y="0" z="-0.5" />
                <pointmax x="16" y="0" z="1.2" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.12" y="-1" z="0.04" />
                        <size x="0.12" y="2" z="0.76" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.36" y="-1" z="-0.12" />
                        <size x="16.0" y="2" z="0.12" />
                    </drawbox>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="15.5" y="-1" z="0" />
                        <size x="0.12" y="2" z="0.8" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <fillbox x="1" y="0" z="0.25">
                        <modefill>void</modefill>
                        <point x="0" y="-1" z="0" />
                        <size x="15.5" y="2" z="0.5" />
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
                    <depth value="0.5" />
                    <pistondir x="1" y="0" z="0" />
                    <waveorder value="1" />
                    <waveheight value="0.05" />
                    <waveperiod value="1.5" />
                    <gainstroke value="1" />
                    <phase value="0" />
                    <ramp value="1" />
                    <savemotion periods="17" periodsteps="50" xpos="5.653" />
                </piston>
            </wavepaddles>
            <damping>
                <dampingzone>
                    <limitmin x="12.5" y="0" z="0" />
                    <limitmax x="15.5" y="0" z="0" />
                    <overlimit value="1" />
                    <redumax value="10" />
                    <factorxyz x="1" y="1" z="1" />
                </dampingzone>
            </damping>
            <gauges>
                <default>
                    <computedt value="0.01" />
                    <output value="true" />
                    <outputdt value="0.01" />
                </default>
                <swl name="L2a">
                    <pointdp coefdp="0.5" />
                    <point0 x="5.653" y="0" z="0.2" />
                    <point2 x="5.653" y="0" z="0.8" />
                </swl>
                <swl name="L2b">
                    <pointdp coefdp="0.5" />
                    <point0 x="6.359" y="0" z="0.2" />
                    <point2 x="6.359" y="0" z="0.8" />
                </swl>
                <swl name="L3a">
                    <pointdp coefdp="0.5" />
                    <point0 x="8.479" y="0" z="0.2" />
                    <point2 x="8.479" y="0" z="0.8" />
                </swl>
                <swl name="L3b">
                    <pointdp coefdp="0.5" />
                    <point0 x="9.186" y="0" z="0.2" />
                    <point2 x="9.186" y="0" z="0.8" />
                </swl>
                <swl name="L4a">
                    <pointdp coefdp="0.5" />
                    <point0 x="11.306" y="0" z="0.2" />
                    <point2 x="11.306" y="0" z="0.8" />
                </swl>
                <swl name="L4b">
                    <pointdp coefdp="0.5" />
                    <point0 x="12.012" y="0" z="0.2" />
                    <point2 x="12.012" y="0" z="0.8" />
                </swl>
            </gauges>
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
            <parameter key="TimeMax" value="27" />
            <parameter key="TimeOut" value="1" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
        </parameters>
    </execution>
</case>
