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
                <pointmax x="5.5" y="0" z="1"/>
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
                    <setmkbound mk="4"/>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="1.9" y="-1" z="0"/>
                        <size x="0.1" y="2" z="0.3"/>
                    </drawbox>
                    <setmkbound mk="5"/>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="2.4" y="-1" z="0"/>
                        <size x="0.1" y="2" z="0.3"/>
                    </drawbox>
                    <setmkbound mk="6"/>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="2.9" y="-1" z="0"/>
                        <size x="0.1" y="2" z="0.3"/>
                    </drawbox>
                    <setmkbound mk="7"/>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="3.4" y="-1" z="0"/>
                        <size x="0.1" y="2" z="0.3"/>
                    </drawbox>
                    <setmkbound mk="0"/>
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.5" y="-1" z="-0.3"/>
                        <size x="5.5" y="2" z="0.3"/>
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
            <objreal ref="4">
                <begin mov="1" start="0"/>
                <mvnull id="1"/>
            </objreal>
            <objreal ref="5">
                <begin mov="1" start="0"/>
                <mvnull id="1"/>
            </objreal>
            <objreal ref="6">
                <begin mov="1" start="0"/>
                <mvnull id="1"/>
            </objreal>
            <objreal ref="7">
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
                    <spectrum value="pierson-moskowitz"/>
                    <discretization value="regular"/>
                    <waveheight value="0.2"/>
                    <waveperiod value="0.3"/>
                    <waves value="10"/>
                    <randomseed value="0"/>
                </piston_spectrum>
                <piston_spectrum>
                    <mkbound value="2"/>
                    <depth value="1"/>
                    <pistondir x="1" y="0" z="0"/>
                    <spectrum value="pierson-moskowitz"/>
                    <discretization value="regular"/>
                    <waveheight value="0.2"/>
                    <waveperiod value="0.5"/>
                    <waves value="10"/>
                    <randomseed value="0"/>
                </piston_spectrum>
                <piston_spectrum>
                    <mkbound value="3"/>
                    <depth value="1"/>
                    <pistondir x="1" y="0" z="0"/>
                    <spectrum value="pierson-moskowitz"/>
                    <discretization value="regular"/>
                    <waveheight value="0.2"/>
                    <waveperiod value="0.7"/>
                    <waves value="10"/>
                    <randomseed value="0"/>
                </piston_spectrum>
                <piston_spectrum>
                    <mkbound value="4"/>
                    <depth value="1"/>
                    <pistondir x="1" y="0" z="0"/>
                    <spectrum value="jonswap"/>
                    <discretization value="regular"/>
                    <waveheight value="0.2"/>
                    <waveperiod value="0.4"/>
                    <peakcoef value="3.3"/>
                    <waves value="10"/>
                    <randomseed value="0"/>
                </piston_spectrum>
                <piston_spectrum>
                    <mkbound value="5"/>
                    <depth value="1"/>
                    <pistondir x="1" y="0" z="0"/>
                    <spectrum value="jonswap"/>
                    <discretization value="regular"/>
                    <waveheight value="0.2"/>
                    <waveperiod value="0.55"/>
                    <peakcoef value="3.3"/>
                    <waves value="10"/>
                    <randomseed value="0"/>
                </piston_spectrum>
                <piston_spectrum>
                    <mkbound value="6"/>
                    <depth value="1"/>
                    <pistondir x="1" y="0" z="0"/>
                    <spectrum value="pierson-moskowitz"/>
                    <discretization value="regular"/>
                    <waveheight value="0.2"/>
                    <waveperiod value="30"/>
                    <waves value="10"/>
                    <randomseed value="0"/>
                </piston_spectrum>
                <piston_spectrum>
                    <mkbound value="7"/>
                    <depth value="1"/>
                    <pistondir x="1" y="0" z="0"/>
                    <spectrum value="pierson-moskowitz"/>
                    <discretization value="regular"/>
                    <waveheight value="0.2"/>
                    <waveperiod value="200"/>
                    <waves value="10"/>
                    <randomseed value="0"/>
                </piston_spectrum>
            </wavepaddles>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2"/>
            <parameter key="Kernel" value="2"/>
            <parameter key="ViscoTreatment" value="1"/>
            <parameter key="Visco" value="0.01"/>
            <parameter key="DensityDT" value="2"/>
            <parameter key="TimeMax" value="0.001"/>
            <parameter key="TimeOut" value="0.001"/>
        </parameters>
    </execution>
</case>
