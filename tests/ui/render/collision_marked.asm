// asmc render -o $TMP/collision_marked
// A program that fails only for a collision is drawn anyway, the collision
// marked in scene.glb (a red cube where and from when the quill meets the
// beam); the exit is a failure.
units mm deg

part Bridge = box(40, 20, 90) + box(40, 20, 90) @ translate(0, 140, 0) + box(40, 160, 20) @ translate(0, 0, 90)
part P = box(60, 40, 20)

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
  stock Bridge at (-400, 100, 0)
  stock P at (-250, 350, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

program UnderTheBeam on Cell {
  AT1 "The bridge" {
    pick Bridge
    place Bridge on Table at (265, -80, 0)
  }

  AT2 "P under the beam, from +x" {
    pick P
    place P on Table at (260, -20, 0) along -x
  }
}
