<?xml version="1.0" encoding="UTF-8"?>
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81"/>
            <rhop0 value="1000"/>
            <hswl value="0" auto="true"/>
            <gamma value="7"/>
            <speedsystem value="0" auto="true"/>
            <coefsound value="20"/>
            <speedsound value="0" auto="true"/>
            <coefh value="1.2"/>
            <cflnumber value="0.2"/>
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9"/>
        <geometry>
            <definition dp="0.1">
                <pointmin x="-1" y="0" z="-1"/>
                <pointmax x="3.5" y="0" z="1"/>
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full"/>
                    <setmkbound mk="1"/>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.4" y="-1" z="0"/>
                        <size x="0.1" y="2" z="0.3"/>
                    </drawbox>
                    <setmkbound mk="2"/>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.9" y="-1" z="0"/>
                        <size x="0.1" y="2" z="0.3"/>
                    </drawbox>
                    <setmkbound mk="3"/>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.4" y="-1" z="0"/>
                        <size x="0.1" y="2" z="0.3"/>
                    </drawbox>
                    <setmkbound mk="0"/>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.5" y="-1" z="-0.3"/>
                        <size x="3.5" y="2" z="0.3"/>
                    </drawbox>
                    <setmkfluid mk="0"/>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.05" y="-1" z="0.05"/>
                        <size x="0.2" y="2" z="0.2"/>
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0"/>
                <mvnull id="1"/>
            </objreal>
            <objreal ref="2">
                <begin mov="1" start="0"/>
                <mvnull id="1"/>
            </objreal>
            <objreal ref="3">
                <begin mov="1" start="0"/>
                <mvnull id="1"/>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <wavepaddles>
                <piston_spectrum>
                    <mkbound value="1"/>
                    <depth value="1"/>
                    <pistondir x="1" y="0" z="0"/>
                    <spectrum value="jonswap"/>
                    <discretization value="random"/>
                    <waveheight value="0.12"/>
                    <waveperiod value="1.8"/>
                    <peakcoef value="3.3"/>
                    <waves value="24"/>
                    <randomseed value="5"/>
                    <ramptime value="2"/>
                    <gainstroke value="1.1"/>
                    <start value="0.1"/>
                    <serieini value="2"/>
                    <saveserie timemin="0" timemax="60" timedt="0.05" xpos="1.5"/>
                    <savemotion time="12" timedt="0.05" xpos="1" zpos="-0.4"/>
                </piston_spectrum>
                <flap_spectrum>
                    <mkbound value="2"/>
                    <depth value="1"/>
                    <variabledraft value="0.1"/>
                    <flapaxis0 x="1.0" y="0" z="0.1"/>
                    <flapaxis1 x="1.0" y="1" z="0.1"/>
                    <spectrum value="pierson-moskowitz"/>
                    <discretization value="random"/>
                    <waveheight value="0.1"/>
                    <waveperiod value="2.2"/>
                    <waves value="18"/>
                    <randomseed value="0"/>
                    <ramptime value="1.5"/>
                    <saveserie timemin="0" timemax="60" timedt="0.05" xpos="0"/>
                    <savemotion time="12" timedt="0.05" xpos="0.5"/>
                </flap_spectrum>
                <flap_spectrum>
                    <mkbound value="3"/>
                    <depth value="1"/>
                    <variabledraft value="0"/>
                    <flapaxis0 x="1.5" y="0" z="0"/>
                    <flapaxis1 x="1.5" y="1" z="0"/>
                    <spectrum value="jonswap"/>
                    <discretization value="regular"/>
                    <waveheight value="0.08"/>
                    <waveperiod value="1.5"/>
                    <peakcoef value="2"/>
                    <waves value="40"/>
                    <randomseed value="4294967295"/>
                    <ramptime value="1"/>
                    <saveserie timemin="0" timemax="100" timedt="0.05" xpos="0"/>
                    <savemotion time="12" timedt="0.05" xpos="0"/>
                </flap_spectrum>
            </wavepaddles>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2"/>
            <parameter key="Kernel" value="2"/>
            <parameter key="ViscoTreatment" value="1"/>
            <parameter key="Visco" value="0.01"/>
            <parameter key="DensityDT" value="2"/>
            <parameter key="TimeMax" value="12"/>
            <parameter key="TimeOut" value="0.1"/>
        </parameters>
    </execution>
</case>
