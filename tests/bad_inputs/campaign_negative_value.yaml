# expect: non-negative
# at: 10
# key: parameters.hawser_stiffness.values[1]
# a campaign value the base case's reader refuses (a negative stiffness)
floatsweep_campaign: 1
name: bad-campaign
base: ../../campaigns/quickstart/two-mass-spring.yaml
design: grid
parameters:
  hawser_stiffness: {path: "connections[hawser].stiffness", values: [934, -1868]}
