<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 65_setdpctes: setdpctes at GenCase defaults (thickness 0.6 dp, any numsides) changes nothing; thickness constants other than 0.6 leave axis-aligned boxes, points and the shapes they do not apply to unchanged; dpctessave, dpctesreset, dpctesload (each save loaded once) -->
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
                    <setdpctes cteline="0.6" ctetriangleweight="0.6" ctetrianglelimits="0.6" ctesphere="0.6" cteellipsoid="0.6" ctecylindertube="0.6" ctecylindercover="0.6" ctespherenumsides="12" ctecylindernumsides="8" cterevolutionnumsides="10" />
                    <setmkbound mk="0" />
                    <drawline><point x="0.034" y="0.054" z="0.054" /><point x="0.374" y="0.314" z="0.524" /></drawline>
                    <setmkbound mk="1" />
                    <drawtriangle><point x="0.034" y="0.604" z="0.054" /><point x="0.414" y="0.634" z="0.174" /><point x="0.204" y="0.904" z="0.604" /></drawtriangle>
                    <setmkbound mk="2" />
                    <drawsphere radius="0.1"><point x="0.204" y="0.204" z="0.804" /></drawsphere>
                    <setmkbound mk="3" />
                    <drawcylinder radius="0.11"><point x="0.204" y="0.654" z="0.704" /><point x="0.204" y="0.654" z="0.974" /></drawcylinder>
                    <setdpctes cteline="1.5" ctesphere="2" ctetriangleweight="0.3" />
                    <setmkbound mk="4" />
                    <drawbox><boxfill>all</boxfill><point x="0.604" y="0.034" z="0.034" /><size x="0.204" y="0.154" z="0.174" /></drawbox>
                    <setmkbound mk="5" />
                    <drawpoints><point x="0.614" y="0.314" z="0.414" /><point x="0.634" y="0.334" z="0.454" /></drawpoints>
                    <setmkbound mk="6" />
                    <drawcylinder radius="0.11"><point x="0.704" y="0.654" z="0.704" /><point x="0.704" y="0.654" z="0.974" /></drawcylinder>
                    <dpctessave />
                    <dpctesreset />
                    <setmkbound mk="7" />
                    <drawline><point x="0.534" y="0.054" z="0.304" /><point x="0.874" y="0.314" z="0.604" /></drawline>
                    <setmkbound mk="8" />
                    <drawsphere radius="0.1"><point x="0.704" y="0.704" z="0.304" /></drawsphere>
                    <dpctesload />
                    <setmkbound mk="9" />
                    <drawbox><boxfill>solid</boxfill><point x="0.904" y="0.504" z="0.504" /><size x="0.104" y="0.104" z="0.104" /></drawbox>
                    <dpctesload />
                    <dpctesreset />
                    <setmkbound mk="10" />
                    <drawtriangle><point x="0.534" y="0.604" z="0.854" /><point x="0.914" y="0.634" z="0.904" /><point x="0.704" y="0.904" z="1.004" /></drawtriangle>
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
