// The pendulum (examples/pendulum.asm) with each move taught through two via
// points, a third and two thirds of the way round from the stock to the goal
// (in angle and reach about the robot's axis), 150 mm over the table.
// `blend 20 mm` on the program rounds every via point within 20 mm instead of
// stopping there (docs/compiling.md, section 5.6).
units mm deg

include "cells/cranfield.asm"

solid SpacerHole = cylinder(r: 4.1, h: 10)
// A pin, a shoulder, a pin: 56 long, the shoulder 16 across.
solid Spacer = cylinder(r: 4, h: 8) + cylinder(r: 8, h: 40) @ translate(0, 0, 8) + cylinder(r: 4, h: 8) @ translate(0, 0, 48)

part Splate1 = box(200, 120, 10) - SpacerHole @ translate(20, 20, 0) - SpacerHole @ translate(20, 100, 0) - SpacerHole @ translate(180, 20, 0) - SpacerHole @ translate(180, 100, 0) - SpacerHole @ translate(110, 60, 0)
part Spacer1 = Spacer
part Spacer2 = Spacer
part Spacer3 = Spacer
part Spacer4 = Spacer
// A pin into Splate1, a collar the Lever rests on, a pin the Lever turns on.
part Shaft = cylinder(r: 4, h: 8) + cylinder(r: 12, h: 25) @ translate(0, 0, 8) + cylinder(r: 4, h: 10) @ translate(0, 0, 33)
part Spiece = box(30, 110, 10) - SpacerHole @ translate(15, 15, 0) - SpacerHole @ translate(15, 95, 0)
part Lever = box(75, 20, 10) - SpacerHole @ translate(15, 10, 0)
// The pocket is blind (10 of 20 deep), so it does not show in the footprint.
part Splate2 = box(200, 120, 20) - box(40, 120, 10) - cylinder(r: 4.1, h: 20) @ translate(180, 20, 0) - cylinder(r: 4.1, h: 20) @ translate(180, 100, 0)

// The Cranfield cell (table, robot, gripper, home), continued with this program's stocks.
workcell Cranfield {
  stock Splate1 at (-450, 200, 0)
  stock Splate2 at (-450, 350, 0)
  stock Spacer1 at (-200, 220, 0)
  stock Spacer2 at (-170, 220, 0)
  stock Spacer3 at (-140, 220, 0)
  stock Spacer4 at (-110, 220, 0)
  stock Shaft at (-200, 270, 0)
  stock Spiece at (-220, 350, 0)
  stock Lever at (-120, 350, 0) yaw 90 deg
}

program Pendulum on Cranfield blend 20 mm {
  T1 "Fixing of Splate1 into table." {
    pick Splate1
    move Splate1 via (-69, 408, 150), (245, 229, 150) to (250, -60, 100)
    place Splate1 on Table at (250, -60, 0) with compliance
  }

  T2 "Insertion of Spacer1 into Splate1." {
    pick Spacer1
    move Spacer1 via (23, 288, 150), (220, 175, 150) to (270, -40, 100)
    place Spacer1 on Splate1 at (270, -40, 2) with compliance
  }

  T3 "Insertion of Spacer2 into Splate1." {
    pick Spacer2
    move Spacer2 via (10, 276, 150), (183, 205, 150) to (270, 40, 100)
    place Spacer2 on Splate1 at (270, 40, 2) with compliance
  }

  T4 "Insertion of Spacer3 into Splate1." {
    pick Spacer3
    move Spacer3 via (56, 313, 150), (298, 227, 150) to (430, -40, 100)
    place Spacer3 on Splate1 at (430, -40, 2) with compliance
  }

  T5 "Insertion of Spacer4 into Splate1." {
    pick Spacer4
    move Spacer4 via (56, 303, 150), (273, 249, 150) to (430, 40, 100)
    place Spacer4 on Splate1 at (430, 40, 2) with compliance
  }

  T6 "Assembly of Shaft on Splate1." {
    pick Shaft
    move Shaft via (34, 342, 150), (261, 236, 150) to (360, 0, 100)
    place Shaft on Splate1 at (360, 0, 2) with compliance
  }

  T7 "Insertion of Spiece into Spacer1 and Spacer2." {
    pick Spiece
    move Spiece via (79, 354, 150), (263, 168, 150) to (255, -55, 120)
    place Spiece on Spacer1, Spacer2 at (255, -55, 50) with compliance
  }

  T8 "Assembly of Lever on Shaft." {
    pick Lever
    rotate Lever by -90 deg about z
    move Lever via (111, 344, 150), (289, 204, 150) to (345, -10, 120)
    place Lever on Shaft at (345, -10, 35) with compliance
  }

  T9 "Assembly of Splate2." {
    pick Splate2
    move Splate2 via (-2, 466, 150), (283, 224, 150) to (250, -60, 140)
    place Splate2 on Spacer3, Spacer4, Spiece at (250, -60, 50) with compliance
  }
}
