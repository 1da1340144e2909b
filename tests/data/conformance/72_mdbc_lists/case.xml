<?xml version="1.0" encoding="UTF-8" ?>
<!-- Conformance probe 72_mdbc_lists: an mDBC-style geometry: a <list> of normal shapes drawn with setactive drawpoints=0, setnormalinvert and half-dp layers, then resetdraw; walls with layers 0,1,2,3, a moving block drawn with setboxlimitmode full and vdp -0.5, a moving paddle of left|right layers, fluid by fillbox -->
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
            <definition dp="0.025" units_comment="metres (m)">
                <pointmin x="-0.2" y="-0.2" z="-0.2" />
                <pointmax x="0.8" y="0.6" z="0.6" />
            </definition>
            <commands>
                <list name="Normals">
                <setactive drawpoints="0" drawshapes="1" />
                <setmkbound mk="0" />
                <setnormalinvert invert="true" />
                <drawbox><boxfill>all^top</boxfill><point x="0" y="0" z="0" /><size x="0.6" y="0.4" z="0.4" /><layers vdp="-0.5" /></drawbox>
                <setnormalinvert invert="false" />
                <setmkbound mk="1" />
                <drawbox><boxfill>solid</boxfill><point x="0.1" y="0.1" z="0.05" /><size x="0.1" y="0.2" z="0.2" /><layers vdp="0.5" /></drawbox>
                <resetdraw />
                <setactive drawpoints="1" drawshapes="1" />
                </list>
                <mainlist>
                    <runlist name="Normals" />
                    <setmkbound mk="0" />
                    <drawbox><boxfill>all^top</boxfill><point x="0" y="0" z="0" /><size x="0.6" y="0.4" z="0.4" /><layers vdp="0,1,2,3" /></drawbox>
                    <setmkbound mk="1" />
                    <setboxlimitmode mode="full" />
                    <drawbox><boxfill>solid</boxfill><point x="0.1" y="0.1" z="0.05" /><size x="0.1" y="0.2" z="0.2" /><layers vdp="-0.5" /></drawbox>
                    <setmkbound mk="2" />
                    <drawbox><boxfill>left|right</boxfill><point x="0.3" y="0.05" z="0.05" /><size x="0.1" y="0.3" z="0.2" /><layers vdp="0,1,2,3" /></drawbox>
                    <setboxlimitmode mode="inner" />
                    <setmkfluid mk="0" />
                    <fillbox x="0.5" y="0.2" z="0.2"><modefill>void</modefill><point x="0" y="0" z="0" /><size x="0.6" y="0.4" z="0.25" /></fillbox>
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0" />
                <mvrect id="1" duration="1"><vel x="0.1" y="0" z="0" /></mvrect>
            </objreal>
            <objreal ref="2">
                <begin mov="1" start="0" />
                <mvrectsinu id="1" duration="1" anglesunits="degrees"><freq x="1" y="0" z="0" /><ampl x="0.02" y="0" z="0" /><phase x="0" y="0" z="0" /></mvrectsinu>
            </objreal>
        </motion>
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
