# Element-wise: three cases, each a (stiffness, separation, fairlead x) triple.
floatsweep_campaign: 1
name: tandem-zip
base: tandem-base.yaml
design: zip
parameters:
  stiffness:  {path: connections[hawser].stiffness, values: [934, 1868, 3736]}
  separation: {path: connections[hawser].unstretched_length, values: [20.5, 30, 50]}
  fairlead_x: {path: lines[ml1].end_b.point[0], values: [8, 10, 12]}
