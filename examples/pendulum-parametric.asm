// The pendulum of examples/pendulum.asm, written with constants, frames and an
// included cell: the base plate's hole pattern is named once, every part that
// stands in the plate is posed in the plate's own frame, and the Cranfield
// cell comes from examples/cells/cranfield.asm. Its plan, trajectories and
// resequenced programs equal the numeric original's.
units mm deg

include "cells/cranfield.asm"

// The base plate and its five holes, from its corner.
const plate_length = 200 mm
const plate_width = 120 mm
const plate_height = 10 mm
const inset = 20 mm
const hole_r = 4.1 mm
const shaft_x = plate_length / 2 + 10 mm
// A pin is 8 long in a hole 10 deep: what stands in the plate sits 2 above it.
const seat = plate_height - 8 mm
// Where the plate is fixed on the table, and how high parts are carried.
const carry = 100 mm

frame Fixture at (250, -60, 0)

solid SpacerHole = cylinder(r: hole_r, h: plate_height)
// A pin, a shoulder, a pin: 56 long, the shoulder 16 across.
solid Spacer = cylinder(r: 4, h: 8) + cylinder(r: 8, h: 40) @ translate(0, 0, 8) + cylinder(r: 4, h: 8) @ translate(0, 0, 48)

part Splate1 = box(plate_length, plate_width, plate_height) - SpacerHole @ translate(inset, inset, 0) - SpacerHole @ translate(inset, plate_width - inset, 0) - SpacerHole @ translate(plate_length - inset, inset, 0) - SpacerHole @ translate(plate_length - inset, plate_width - inset, 0) - SpacerHole @ translate(shaft_x, plate_width / 2, 0)
part Spacer1 = Spacer
part Spacer2 = Spacer
part Spacer3 = Spacer
part Spacer4 = Spacer
// A pin into Splate1, a collar the Lever rests on, a pin the Lever turns on.
part Shaft = cylinder(r: 4, h: 8) + cylinder(r: 12, h: 25) @ translate(0, 0, 8) + cylinder(r: 4, h: 10) @ translate(0, 0, 33)
part Spiece = box(30, 110, 10) - SpacerHole @ translate(15, 15, 0) - SpacerHole @ translate(15, 95, 0)
part Lever = box(75, 20, 10) - SpacerHole @ translate(15, 10, 0)
// The pocket is blind (10 of 20 deep), so it does not show in the footprint.
part Splate2 = box(plate_length, plate_width, 20) - box(40, plate_width, 10) - cylinder(r: hole_r, h: 20) @ translate(plate_length - inset, inset, 0) - cylinder(r: hole_r, h: 20) @ translate(plate_length - inset, plate_width - inset, 0)

// The cell's table, robot and gripper are shared; the stocks are this program's.
workcell Cranfield {
  stock Splate1 at (-450, 200, 0)
  stock Splate2 at (-450, 350, 0)
  stock Spacer1 at (0, 0, 0) in Feeder
  stock Spacer2 at (30, 0, 0) in Feeder
  stock Spacer3 at (2 * 30, 0, 0) in Feeder
  stock Spacer4 at (3 * 30, 0, 0) in Feeder
  stock Shaft at (0, 50, 0) in Feeder
  stock Spiece at (-220, 350, 0)
  stock Lever at (-120, 350, 0) yaw 90 deg
}

program Pendulum on Cranfield {
  T1 "Fixing of Splate1 into table." {
    pick Splate1
    move Splate1 to (0, 0, carry) in Fixture
    place Splate1 on Table at (0, 0, 0) in Fixture with compliance
  }

  T2 "Insertion of Spacer1 into Splate1." {
    pick Spacer1
    move Spacer1 to (inset, inset, carry) in Splate1
    place Spacer1 on Splate1 at (inset, inset, seat) in Splate1 with compliance
  }

  T3 "Insertion of Spacer2 into Splate1." {
    pick Spacer2
    move Spacer2 to (inset, plate_width - inset, carry) in Splate1
    place Spacer2 on Splate1 at (inset, plate_width - inset, seat) in Splate1 with compliance
  }

  T4 "Insertion of Spacer3 into Splate1." {
    pick Spacer3
    move Spacer3 to (plate_length - inset, inset, carry) in Splate1
    place Spacer3 on Splate1 at (plate_length - inset, inset, seat) in Splate1 with compliance
  }

  T5 "Insertion of Spacer4 into Splate1." {
    pick Spacer4
    move Spacer4 to (plate_length - inset, plate_width - inset, carry) in Splate1
    place Spacer4 on Splate1 at (plate_length - inset, plate_width - inset, seat) in Splate1 with compliance
  }

  T6 "Assembly of Shaft on Splate1." {
    pick Shaft
    move Shaft to (shaft_x, plate_width / 2, carry) in Splate1
    place Shaft on Splate1 at (shaft_x, plate_width / 2, seat) in Splate1 with compliance
  }

  T7 "Insertion of Spiece into Spacer1 and Spacer2." {
    pick Spiece
    move Spiece to (5, 5, 120) in Splate1
    place Spiece on Spacer1, Spacer2 at (5, 5, 50) in Splate1 with compliance
  }

  T8 "Assembly of Lever on Shaft." {
    pick Lever
    rotate Lever by -90 deg about z
    move Lever to (95, 50, 120) in Splate1
    place Lever on Shaft at (95, 50, 35) in Splate1 with compliance
  }

  T9 "Assembly of Splate2." {
    pick Splate2
    move Splate2 to (0, 0, 140) in Splate1
    place Splate2 on Spacer3, Spacer4, Spiece at (0, 0, 50) in Splate1 with compliance
  }
}
