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
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.0" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02">
                <pointmin x="-0.2" y="0" z="-0.2" />
                <pointmax x="0.6" y="0" z="0.6" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.06" y="0" z="-0.06" />
                        <size x="0.52" y="0" z="0.04" />
                    </drawbox>
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.06" y="0" z="0" />
                        <size x="0.04" y="0" z="0.44" />
                    </drawbox>
                    <setmkbound mk="2" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.42" y="0" z="0" />
                        <size x="0.04" y="0" z="0.44" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="0.4" y="0" z="0.3" />
                    </drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <initialize>
                <boundnormal_plane mkbound="0">
                    <point auto="true" />
                    <normal x="0" y="0" z="1" />
                    <maxdisth v="2" />
                </boundnormal_plane>
                <boundnormal_plane mkbound="1">
                    <point auto="true" />
                    <normal x="1" y="0" z="0" />
                    <maxdisth v="2" />
                </boundnormal_plane>
                <boundnormal_plane mkbound="2">
                    <point auto="true" />
                    <normal x="-1" y="0" z="0" />
                    <maxdisth v="2" />
                </boundnormal_plane>
            </initialize>
        </special>
        <parameters>
            <parameter key="Boundary" value="2" />
            <parameter key="SlipMode" value="3" />
            <parameter key="StepAlgorithm" value="1" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.1" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="1" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="TimeMax" value="1.0" />
            <parameter key="TimeOut" value="0.05" />
        </parameters>
    </execution>
</case>
