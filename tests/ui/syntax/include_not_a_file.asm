// asmc check
units mm deg
// A directory, and a device that never ends: neither is read.
include "included"
include "/dev/zero"
part P = box(40, 40, 20)
