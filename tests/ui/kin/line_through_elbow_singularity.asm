// asmc compile --rate 10 -o /dev/null
// A straight line out to where the UR5e's arm is stretched flat: the elbow
// singularity, where the line would need infinite joint speed. (A 100 mm
// tool keeps the wrist off the part: with none, its housing is at the part.)
units mm deg

part P = box(10, 10, 10)

workcell Cell {
  table Table = box(2400, 2400, 20) @ translate(-1200, -1200, -20)
  robot Arm ur5e {
    tool (0, 0, 100)
  }
  gripper Grip opening 0..50
  stock P at (-705, -138.3, 0)
}

program Reach on Cell {
  T "Carry the part out to full reach" {
    pick P
    move P to (-885.6, -138.3, 193.6) linear
    place P on Table at (-600, -138.3, 0)
  }
}
