// asmc compile --rate 10 -o /dev/null
// A 240 mm bar, held at its middle, slides along -x through the window of a
// bracket until 70 mm of it stick out on the other side. Started 50 mm from
// its goal (the default), the bar would come down into the bracket: `from 130
// mm` starts it clear, and the insertion goes the whole way.
units mm deg

const window = 30 mm
part Bracket = box(10, 60, 60) - box(10, window, window) @ translate(0, 15, 15)
part Bar = box(240, 20, 20)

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
  stock Bracket at (-400, 100, 0)
  stock Bar at (-250, 350, 0)
  home theta1 0, a2 300, d3 0, roll 0
}

frame Fixture at (270, -30, 0)

program ThroughTheWindow on Cell {
  AT1 "The bracket" {
    pick Bracket
    place Bracket on Table at (0, 0, 0) in Fixture
  }

  AT2 "The bar through the window, from +x" {
    pick Bar approach 30 mm depart 40 mm
    place Bar on Bracket at (-60, 20, 15) in Fixture along -x from 130 mm depart 60 mm speed 50%
  }
}
