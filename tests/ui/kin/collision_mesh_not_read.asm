// asmc compile --rate 10 -o /dev/null
// W0313: a UR5e from a URDF whose upper arm and forearm have collision meshes
// the checks cannot read (a COLLADA file, an STL cut short): each link is
// checked as a bar instead, and said so. The base's STL box is read (as its
// convex hull) and checked.
units mm deg

part P1 = box(40, 40, 20)

workcell Cell {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  robot Arm urdf "../../data/urdf/render/ur5e_collision_meshes.urdf" {
    tool (0, 0, 150)
    amax 180 deg/s2
  }
  gripper Grip opening 0..130 actuation 0.2 s
  stock P1 at (400, 200, 0)
}

program Move on Cell {
  T1 "Move P1." {
    pick P1
    place P1 on Table at (450, -150, 0)
  }
}
