# Plots of a ship_landing result CSV (gnuplot 5.4, SVG):
#   gnuplot -e "csv='results/ship_landing.csv'; out='results'" scenarios/ship_landing_plots.gp
# trajectory.svg (3-D path of helicopter and landing spot), velocities.svg (against the
# pilot's references), controls.svg (the four controls, deg).
set datafile separator ','
set datafile columnheaders
set terminal svg size 1000,700 dynamic font 'sans,11'
deg = 180.0 / pi
every = 'every 10'

set output out.'/trajectory.svg'
set title 'Puma flown by the SYCOS pilot onto the frigate (earth axes)'
set xlabel 'north [m]'; set ylabel 'east [m]'; set zlabel 'height [m]' rotate
set view 60, 20
set ticslevel 0
splot csv every 10 using "heli.north":"heli.east":(-column("heli.down")) with lines lw 2 title 'helicopter', \
      csv every 10 using "ship.spot_position_north":"ship.spot_position_east":(-column("ship.spot_position_down")) with lines lw 2 title 'landing spot', \
      csv every 10 using "pilot.reference_north":"pilot.reference_east":(-column("pilot.reference_down")) with lines dt 2 title 'reference'

set output out.'/velocities.svg'
unset title
set multiplot layout 4,1 title 'Earth velocities and heading rate against the references'
set xlabel ''
set ylabel 'north [m/s]'
plot csv every 10 using "time":"heli.velocity_north" with lines title 'helicopter', '' every 10 using "time":"pilot.reference_velocity_north" with lines dt 2 title 'reference'
set ylabel 'east [m/s]'
plot csv every 10 using "time":"heli.velocity_east" with lines title 'helicopter', '' every 10 using "time":"pilot.reference_velocity_east" with lines dt 2 title 'reference'
set ylabel 'down [m/s]'
plot csv every 10 using "time":"heli.velocity_down" with lines title 'helicopter', '' every 10 using "time":"pilot.reference_velocity_down" with lines dt 2 title 'reference'
set ylabel 'heading rate [deg/s]'
set xlabel 'time [s]'
plot csv every 10 using "time":(column("heli.heading_rate")*deg) with lines title 'helicopter', '' every 10 using "time":(column("pilot.reference_heading_rate")*deg) with lines dt 2 title 'reference'
unset multiplot

set output out.'/controls.svg'
set multiplot layout 4,1 title 'Controls (after the actuators) [deg]'
set xlabel ''
set ylabel 'collective'
plot csv every 10 using "time":(column("actuators.ch1_position")*deg) with lines notitle
set ylabel 'longitudinal cyclic'
plot csv every 10 using "time":(column("actuators.ch2_position")*deg) with lines notitle
set ylabel 'lateral cyclic'
plot csv every 10 using "time":(column("actuators.ch3_position")*deg) with lines notitle
set ylabel 'tail collective'
set xlabel 'time [s]'
plot csv every 10 using "time":(column("actuators.ch4_position")*deg) with lines notitle
unset multiplot
