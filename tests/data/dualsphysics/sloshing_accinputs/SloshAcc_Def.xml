<?xml version="1.0" encoding="UTF-8" ?>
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
            <definition dp="0.02">
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="0.5" y="0" z="0.3" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="0.4" y="2" z="0.1" />
                    </drawbox>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="0.4" y="2" z="0.25" />
                    </drawbox>
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="-0.02" y="-1" z="-0.02" />
                        <size x="0.44" y="2" z="0.27" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
        
    </casedef>
    <execution>
        <special>
            <accinputs>
                <accinput mkfluid="0">
                    <acccentre x="0.2" y="0" z="0.05" />
                    <globalgravity value="1" />
                    <acctimesfile value="tank_acc.csv" />
                </accinput>
            </accinputs>
        </special>
        <parameters>
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.01" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="2" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="CoefDtMin" value="0.05" />
            <parameter key="DtIni" value="0" />
            <parameter key="DtMin" value="0" />
            <parameter key="DtAllParticles" value="0" />
            <parameter key="TimeMax" value="1.5" />
            <parameter key="TimeOut" value="0.02" />
            <parameter key="RhopOutMin" value="700" />
            <parameter key="RhopOutMax" value="1300" />
            <simulationdomain>
                <posmin x="default - 10%" y="default" z="default - 10%" />
                <posmax x="default + 10%" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
