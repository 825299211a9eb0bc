// asmc compile --rate 10 -o /dev/null
// A wall stands between P's stock and its goal; the taught via point is
// behind it, low. The default joint move there takes the gripper through
// the wall; the compiler plans a path over it (the `planned` line).
units mm deg

part Wall = box(20, 200, 150)
part P = box(40, 20, 10)

workcell Cell {
  table Table = box(1600, 1600, 20) @ translate(-800, -800, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
  stock Wall at (-400, 100, 0)
  stock P at (-300, 300, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program Detour on Cell {
  AT1 "The wall" {
    pick Wall
    place Wall on Table at (170, -100, 0)
  }

  AT2 "P behind the wall" {
    pick P
    move P via (110, -10, 30) to (110, -10, 10)
    place P on Table at (110, -10, 0)
  }
}
