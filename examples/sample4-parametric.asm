// The 4-part sample of examples/sample4.asm, written with constants, a frame
// and the shared cell of examples/cells/thesis.asm. Its plan, trajectory and
// resequenced programs equal the numeric original's.
units mm deg

include "cells/thesis.asm"

const height = 20 mm
// The gap between P1 and P2 that the bar P3 bridges.
const gap = 40 mm
const carry = 80 mm

// The corner of P1, where the assembly starts.
frame Site at (200, -20, 0)

part P1 = box(40, 40, height)
part P2 = box(40, 100, height)
// A bar with a through hole over the gap between P1 and P2.
part P3 = box(40 + gap + 40, 40, 10) - cylinder(r: 5, h: 10) @ translate(40 + gap / 2, 20, 0)
part P4 = cylinder(r: 15, h: 30)

workcell Cell {
  gripper Grip opening 0..130 actuation 0.2 s
  stock P1 at (-300, 300, 0)
  stock P2 at (-200, 300, 0)
  stock P3 at (-300, 420, 0)
  stock P4 at (-120, 330, 0)
}

program Sample on Cell {
  AT1 "Fixing of P1 to Table" {
    pick P1
    move P1 to (0, 0, carry) in Site
    place P1 on Table at (0, 0, 0) in Site with compliance
  }

  AT2 "Fixing of P2 to Table" {
    pick P2
    move P2 to (40 + gap, 0, carry) in Site
    place P2 on Table at (40 + gap, 0, 0) in Site with compliance
  }

  AT3 "Assembly of P3 on P1 and P2" {
    pick P3
    move P3 to (0, 0, 100) in Site
    place P3 on P1, P2 at (0, 0, height) in P1
  }

  AT4 "Assembly of P4 on P2" {
    pick P4
    move P4 to (20, 70, 100) in P2
    place P4 on P2 at (20, 70, height) in P2
  }
}
