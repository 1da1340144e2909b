<?xml version="1.0" encoding="UTF-8" ?>
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <rhopgradient value="2" />
            <hswl value="0" auto="true" />
            <gamma value="7" />
            <speedsystem value="0" auto="true" />
            <coefsound value="10" />
            <speedsound value="0" auto="true" />
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02" units_comment="metres (m)">
                <pointmin x="-0.2" y="0" z="-0.1" />
                <pointmax x="2.3" y="0" z="0.6" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="2" y="2" z="0.2" />
                    </drawbox>
                    <setmkfluid mk="1" />
                    <drawbox>
                        <boxfill>left</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="2" y="2" z="0.2" />
                    </drawbox>
                    <setmkfluid mk="2" />
                    <drawbox>
                        <boxfill>right</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="2" y="2" z="0.2" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.1" y="-1" z="-0.06" />
                        <size x="2.2" y="2" z="0.06" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <initialize>
                <fluidvelocity mkfluid="0">
                    <direction x="1" y="0" z="0" />
                    <velocity v="0.5" />
                </fluidvelocity>
            </initialize>
            <inout>
                <determlimit value="1e+3" />
                <inoutzone>
                    <refilling value="2" />
                    <inputtreatment value="2" />
                    <layers value="4" />
                    <zone2d>
                        <particles mkfluid="1" direction="right" />
                    </zone2d>
                    <imposevelocity mode="1">
                        <velocityfile file="inlet_velocity.csv" />
                    </imposevelocity>
                    <imposerhop mode="1" />
                    <imposezsurf mode="1">
                        <zsurftimes>
                            <timevalue time="0.0" zsurf="0.2" />
                            <timevalue time="0.4" zsurf="0.23" />
                            <timevalue time="1.0" zsurf="0.23" />
                        </zsurftimes>
                        <remove value="true" />
                    </imposezsurf>
                </inoutzone>
                <inoutzone>
                    <refilling value="0" />
                    <inputtreatment value="1" />
                    <layers value="4" />
                    <zone2d>
                        <particles mkfluid="2" direction="left" />
                    </zone2d>
                    <imposevelocity mode="2" />
                    <imposerhop mode="2" />
                    <imposezsurf mode="2">
                        <zsurf0 value="0.2" />
                        <savevtk value="true" />
                    </imposezsurf>
                </inoutzone>
            </inout>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" />
            <parameter key="Boundary" value="1" />
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="1" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtAllParticles" value="0" />
            <parameter key="TimeMax" value="3" />
            <parameter key="TimeOut" value="0.05" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default" y="default" z="default" />
                <posmax x="default" y="default" z="default + 0.3" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
