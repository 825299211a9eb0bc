// asmc render -o $TMP/mesh_not_drawn
// W0501: a UR5e from a URDF whose upper arm has a COLLADA mesh and whose
// forearm has a binary STL cut short; both are left out of scene.glb, each
// link drawn from its collision cylinder, and the pictures are written.
units mm deg

part P1 = box(40, 40, 20)

workcell Cell {
  table Table = box(1200, 1200, 20) @ translate(-600, -600, -20)
  robot Arm urdf "../../data/urdf/render/ur5e_meshes.urdf" {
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
