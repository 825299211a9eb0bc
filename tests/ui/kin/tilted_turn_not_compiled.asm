// asmc compile --rate 10 -o /dev/null
units mm deg

part P = box(40, 40, 20)

workcell Cell {
  table Table = box(1600, 1600, 20) @ translate(-800, -800, -20)
  robot Arm serial {
    joint j1 revolute z at (0, 0, 400) range -170..170 deg vmax 90 deg/s amax 180 deg/s2
    joint pitch revolute x at (300, 0, 0) range -90..90 deg vmax 90 deg/s amax 180 deg/s2
    joint j3 prismatic -z range 0..420 vmax 300 mm/s amax 600 mm/s2
    joint roll revolute z range -180..180 deg vmax 180 deg/s amax 360 deg/s2
  }
  gripper Grip opening 0..130
  stock P at (280, -20, 0)
  home j1 0, pitch 0, j3 0, roll 0
}

program Turn on Cell {
  T "Tip the part over and back" {
    pick P
    rotate P by 90 deg about x
    rotate P by -90 deg about x
    place P on Table at (-20, 280, 0)
  }
}
