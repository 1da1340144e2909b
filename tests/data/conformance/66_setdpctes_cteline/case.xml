<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 66_setdpctes_cteline: setdpctes cteline (0.6 default, 0.5, 0.866, 1): a line takes the nodes closer than cteline*dp to its snapped segment (drawline, drawlines, drawlineto, a zero-length line) -->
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
            <definition dp="0.02" units_comment="metres (m)">
                <pointmin x="-0.05" y="-0.05" z="-0.05" />
                <pointmax x="1.1" y="1.1" z="1.1" />
            </definition>
            <commands>
                <mainlist>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawline><point x="0.034" y="0.054" z="0.054" /><point x="0.374" y="0.314" z="0.524" /></drawline>
                    <setdpctes cteline="0.5" />
                    <setmkbound mk="1" />
                    <drawline><point x="0.434" y="0.054" z="0.054" /><point x="0.774" y="0.314" z="0.524" /></drawline>
                    <setdpctes cteline="0.866" />
                    <setmkbound mk="2" />
                    <drawlines><point x="0.034" y="0.454" z="0.054" /><point x="0.374" y="0.714" z="0.524" /><point x="0.614" y="0.5" z="0.9" /></drawlines>
                    <setdpctes cteline="1" />
                    <setmkbound mk="3" />
                    <setlinebegin x="0.05" y="0.9" z="0.6" />
                    <drawlineto x="0.9" y="0.9" z="0.61" />
                    <drawlineto x="0.9" y="0.5" z="1.0" />
                    <setmkbound mk="4" />
                    <drawline><point x="0.5" y="0.1" z="0.7" /><point x="0.5" y="0.1" z="0.7" /></drawline>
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
