// asmc compile --rate 10 -o /dev/null
// A UR5e kept `elbow down` takes P from a feeder shelf 300 mm high (part of
// the table) and sets it on the table top at (0, 500, 0). On the way down of
// `place P: insert` (a straight line), the elbow sinks below the tool: the
// upper arm, the bar moved by the shoulder joint, goes through the table top.
// E0304 must name `Arm/shoulder` and `Table`, during `place P: insert`.
units mm deg

part P = box(40, 40, 20)

workcell Cell {
  table Table = box(2000, 2000, 20) @ translate(-1000, -1000, -20) + box(200, 200, 300) @ translate(550, -100, 0)
  robot Arm ur5e {
    tool (0, 0, 150)
    config shoulder right elbow down
  }
  gripper Grip opening 0..80 actuation 0.2 s
  stock P at (630, -20, 300)
}

program Low on Cell {
  AT1 "P from the shelf down onto the table" {
    pick P
    place P on Table at (0, 500, 0)
  }
}
