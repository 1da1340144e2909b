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
                    <setmkbound mk="3" />
                    <drawcylinder radius="0.05">
                        <point x="0.2" y="-0.1" z="0.2" />
                        <point x="0.2" y="0.1" z="0.2" />
                    </drawcylinder>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="3" rhopbody="500">
                <angularvelini x="0" y="-8" z="0" units_comment="rad/s" />
            </floating>
        </floatings>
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
                <boundnormal_cylinder mkbound="3">
                    <center1 x="0.2" y="-1" z="0.2" />
                    <center2 x="0.2" y="1" z="0.2" />
                    <radius v="0.07" />
                    <inside v="true" />
                    <maxdisth v="2" />
                </boundnormal_cylinder>
            </initialize>
        </special>
        <parameters>
            <parameter key="Boundary" value="2" />
            <parameter key="SlipMode" value="2" />
            <parameter key="StepAlgorithm" value="2" />
            <parameter key="Kernel" value="2" />
            <parameter key="ViscoTreatment" value="1" />
            <parameter key="Visco" value="0.1" />
            <parameter key="ViscoBoundFactor" value="1" />
            <parameter key="DensityDT" value="1" />
            <parameter key="DensityDTvalue" value="0.1" />
            <parameter key="Shifting" value="0" />
            <parameter key="TimeMax" value="0.5" />
            <parameter key="TimeOut" value="0.01" />
        </parameters>
    </execution>
</case>
