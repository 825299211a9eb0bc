// asmc compile --rate 10 -o /dev/null
// P waits in stock 10 mm from a tall part, Tall, also in stock. The empty
// gripper comes down on P with its jaws across P's 30 mm side (along y); its
// body, 90 mm wide along the jaws, reaches 45 mm from P's centre, 20 mm into
// Tall, while the fingers keep 2 mm clear. E0304 must name `Grip/body` and
// `Tall`, during `pick P: descend`.
units mm deg

part P = box(60, 30, 20)
part Tall = box(20, 100, 150)

workcell Cell {
  table Table = box(1600, 1600, 20) @ translate(-800, -800, -20)
  robot Arm cylindrical {
    d1 600
    joint theta1 revolute z range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint a2 prismatic x range 100..700 vmax 400 mm/s amax 800 mm/s2
    joint d3 prismatic -z range 0..600 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..80 actuation 0.2 s body (90, 40, 40)
  stock P at (-330, 300, 0)
  stock Tall at (-400, 360, 0) yaw -90 deg
  home theta1 0, a2 300, d3 0, roll 0
}

program Crowded on Cell {
  AT1 "P, from beside Tall" {
    pick P
    place P on Table at (250, -15, 0)
  }

  AT2 "Tall" {
    pick Tall
    place Tall on Table at (250, 100, 0) yaw -90 deg
  }
}
