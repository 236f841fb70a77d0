# Plots of a ship_landing result CSV (gnuplot 5.4, SVG):
#   gnuplot -e "csv='results/ship_landing.csv'; out='results'" scenarios/ship_landing_plots.gp
# trajectory.svg (3-D path of helicopter and landing spot), approach.svg (side and plan views
# relative to the moving landing spot, whole approach and the last 30 s), velocities.svg
# (against the pilot's references), controls.svg (the four controls, deg).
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

# Relative to the landing spot, which sails north with the ship: what the deck crew sees.
set output out.'/approach.svg'
unset title
unset zlabel
set multiplot layout 2,2 title 'Approach relative to the landing spot (ship axes are north/east here: ship heading north)'
ahead(c) = column("heli.north") - column("ship.spot_position_north")
right(c) = column("heli.east") - column("ship.spot_position_east")
above(c) = column("ship.spot_position_down") - column("heli.down")
ref_ahead(c) = column("pilot.reference_north") - column("ship.spot_position_north")
ref_above(c) = column("ship.spot_position_down") - column("pilot.reference_down")
ref_right(c) = column("pilot.reference_east") - column("ship.spot_position_east")
set xlabel 'ahead of the spot [m]'; set ylabel 'height of the cg above the deck [m]'
plot csv every 10 using (ahead(0)):(above(0)) with lines lw 2 title 'helicopter', \
     '' every 10 using (ref_ahead(0)):(ref_above(0)) with lines dt 2 title 'reference'
set xlabel 'ahead of the spot [m]'; set ylabel 'to the right of the spot [m]'
plot csv every 10 using (ahead(0)):(right(0)) with lines lw 2 title 'helicopter', \
     '' every 10 using (ref_ahead(0)):(ref_right(0)) with lines dt 2 title 'reference'
t_end = 190.0
set xlabel 'time [s]'; set ylabel 'height above the deck, last 30 s [m]'
set xrange [t_end - 30:t_end]
plot csv every 5 using "time":((column("time") > t_end - 30) ? above(0) : 1/0) with lines lw 2 title 'helicopter', \
     '' every 5 using "time":((column("time") > t_end - 30) ? ref_above(0) : 1/0) with lines dt 2 title 'reference'
set xlabel 'ahead of the spot, last 30 s [m]'; set ylabel 'to the right, last 30 s [m]'
set autoscale x
plot csv every 5 using ((column("time") > t_end - 30) ? ahead(0) : 1/0):(right(0)) with lines lw 2 title 'helicopter', \
     '' using (0):(0) every ::0::0 with points pt 7 ps 1.5 title 'landing spot'
unset multiplot
set autoscale x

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
