<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 69_half_nodes: box corners exactly half way between nodes (point and size, point and endpoint): GenCase rounds round((x - pointmin)/dp) in double precision with no tolerance, so a half goes up or down as its binary rounding takes it (one node fewer than rounding every half up) -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.05" units_comment="metres (m)">
                <pointmin x="-0.3" y="-0.3" z="-0.3" />
                <pointmax x="1.5" y="1.3" z="0.8" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" /><drawbox><boxfill>solid</boxfill><point x="0.025" y="0.0" z="0.0" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="1" /><drawbox><boxfill>solid</boxfill><point x="0.075" y="0.12" z="0.0" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="2" /><drawbox><boxfill>solid</boxfill><point x="0.125" y="0.24" z="0.0" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="3" /><drawbox><boxfill>solid</boxfill><point x="0.175" y="0.36" z="0.0" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="4" /><drawbox><boxfill>solid</boxfill><point x="0.225" y="0.48" z="0.0" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="5" /><drawbox><boxfill>solid</boxfill><point x="0.275" y="0.6" z="0.0" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="6" /><drawbox><boxfill>solid</boxfill><point x="0.325" y="0.72" z="0.0" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="7" /><drawbox><boxfill>solid</boxfill><point x="0.375" y="0.84" z="0.0" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="8" /><drawbox><boxfill>solid</boxfill><point x="0.425" y="0.96" z="0.0" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="9" /><drawbox><boxfill>solid</boxfill><point x="0.475" y="1.08" z="0.0" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="10" /><drawbox><boxfill>solid</boxfill><point x="0.525" y="0.0" z="0.12" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="11" /><drawbox><boxfill>solid</boxfill><point x="0.575" y="0.12" z="0.12" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="12" /><drawbox><boxfill>solid</boxfill><point x="0.625" y="0.24" z="0.12" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="13" /><drawbox><boxfill>solid</boxfill><point x="0.675" y="0.36" z="0.12" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="14" /><drawbox><boxfill>solid</boxfill><point x="0.725" y="0.48" z="0.12" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="15" /><drawbox><boxfill>solid</boxfill><point x="0.775" y="0.6" z="0.12" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="16" /><drawbox><boxfill>solid</boxfill><point x="0.825" y="0.72" z="0.12" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="17" /><drawbox><boxfill>solid</boxfill><point x="0.875" y="0.84" z="0.12" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="18" /><drawbox><boxfill>solid</boxfill><point x="0.925" y="0.96" z="0.12" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="19" /><drawbox><boxfill>solid</boxfill><point x="0.975" y="1.08" z="0.12" /><size x="0.1" y="0.05" z="0.05" /></drawbox>
                    <setmkbound mk="20" /><drawbox><boxfill>solid</boxfill><point x="0.025" y="0.0" z="0.3" /><endpoint x="0.125" y="0.05" z="0.35" /></drawbox>
                    <setmkbound mk="21" /><drawbox><boxfill>solid</boxfill><point x="0.075" y="0.12" z="0.3" /><endpoint x="0.175" y="0.16999999999999998" z="0.35" /></drawbox>
                    <setmkbound mk="22" /><drawbox><boxfill>solid</boxfill><point x="0.125" y="0.24" z="0.3" /><endpoint x="0.225" y="0.29" z="0.35" /></drawbox>
                    <setmkbound mk="23" /><drawbox><boxfill>solid</boxfill><point x="0.175" y="0.36" z="0.3" /><endpoint x="0.275" y="0.41" z="0.35" /></drawbox>
                    <setmkbound mk="24" /><drawbox><boxfill>solid</boxfill><point x="0.225" y="0.48" z="0.3" /><endpoint x="0.325" y="0.53" z="0.35" /></drawbox>
                    <setmkbound mk="25" /><drawbox><boxfill>solid</boxfill><point x="0.275" y="0.6" z="0.3" /><endpoint x="0.375" y="0.65" z="0.35" /></drawbox>
                    <setmkbound mk="26" /><drawbox><boxfill>solid</boxfill><point x="0.325" y="0.72" z="0.3" /><endpoint x="0.425" y="0.77" z="0.35" /></drawbox>
                    <setmkbound mk="27" /><drawbox><boxfill>solid</boxfill><point x="0.375" y="0.84" z="0.3" /><endpoint x="0.475" y="0.89" z="0.35" /></drawbox>
                    <setmkbound mk="28" /><drawbox><boxfill>solid</boxfill><point x="0.425" y="0.96" z="0.3" /><endpoint x="0.525" y="1.01" z="0.35" /></drawbox>
                    <setmkbound mk="29" /><drawbox><boxfill>solid</boxfill><point x="0.475" y="1.08" z="0.3" /><endpoint x="0.575" y="1.1300000000000001" z="0.35" /></drawbox>
                    <setmkbound mk="30" /><drawbox><boxfill>solid</boxfill><point x="0.525" y="0.0" z="0.42" /><endpoint x="0.625" y="0.05" z="0.47" /></drawbox>
                    <setmkbound mk="31" /><drawbox><boxfill>solid</boxfill><point x="0.575" y="0.12" z="0.42" /><endpoint x="0.675" y="0.16999999999999998" z="0.47" /></drawbox>
                    <setmkbound mk="32" /><drawbox><boxfill>solid</boxfill><point x="0.625" y="0.24" z="0.42" /><endpoint x="0.725" y="0.29" z="0.47" /></drawbox>
                    <setmkbound mk="33" /><drawbox><boxfill>solid</boxfill><point x="0.675" y="0.36" z="0.42" /><endpoint x="0.775" y="0.41" z="0.47" /></drawbox>
                    <setmkbound mk="34" /><drawbox><boxfill>solid</boxfill><point x="0.725" y="0.48" z="0.42" /><endpoint x="0.825" y="0.53" z="0.47" /></drawbox>
                    <setmkbound mk="35" /><drawbox><boxfill>solid</boxfill><point x="0.775" y="0.6" z="0.42" /><endpoint x="0.875" y="0.65" z="0.47" /></drawbox>
                    <setmkbound mk="36" /><drawbox><boxfill>solid</boxfill><point x="0.825" y="0.72" z="0.42" /><endpoint x="0.925" y="0.77" z="0.47" /></drawbox>
                    <setmkbound mk="37" /><drawbox><boxfill>solid</boxfill><point x="0.875" y="0.84" z="0.42" /><endpoint x="0.975" y="0.89" z="0.47" /></drawbox>
                    <setmkbound mk="38" /><drawbox><boxfill>solid</boxfill><point x="0.925" y="0.96" z="0.42" /><endpoint x="1.025" y="1.01" z="0.47" /></drawbox>
                    <setmkbound mk="39" /><drawbox><boxfill>solid</boxfill><point x="0.975" y="1.08" z="0.42" /><endpoint x="1.075" y="1.1300000000000001" z="0.47" /></drawbox>
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="TimeMax" value="1" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.1" comment="Time out data" units_comment="seconds" />
        </parameters>
    </execution>
</case>
