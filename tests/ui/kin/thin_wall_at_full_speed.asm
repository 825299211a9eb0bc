// asmc compile --rate 10 -o /dev/null
// A wall 0.5 mm thick stands across the x axis at x = 250; P is carried along
// x, 30 mm above the table, straight through it: the last leg of the `move`
// is `linear`, and 100 mm into it the reach a2 is at its vmax, 400 mm/s, so P
// crosses the wall's 0.5 mm in 1.3 ms, far less than a sample (0.1 s at
// --rate 10, 20 ms in a 50 Hz check). P leads the gripper (its fingers close
// across its 30 mm side, along y). E0304 must name `P` and `Wall`, during
// `move P`.
units mm deg

part Wall = box(0.5, 200, 150)
part P = box(60, 30, 20)

workcell Cell {
  table Table = box(1600, 1600, 20) @ translate(-800, -800, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..80 actuation 0.2 s
  stock Wall at (-400, 100, 0)
  stock P at (-250, 350, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program Through on Cell {
  AT1 "The wall" {
    pick Wall
    place Wall on Table at (250, -100, 0)
  }

  AT2 "P, straight through the wall" {
    pick P
    move P via (120, -15, 30) to (400, -15, 30) linear
    place P on Table at (400, -15, 0)
  }
}
