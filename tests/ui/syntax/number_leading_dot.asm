// asmc check
units mm deg s
workcell Cell {
  gripper Grip opening 0..80 actuation .2 s
}
