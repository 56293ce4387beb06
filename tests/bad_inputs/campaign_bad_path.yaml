# expect: hawsr
# at: 10
# key: parameters.hawser_stiffness.path
# a campaign parameter whose key path names no connection of the base case
floatsweep_campaign: 1
name: bad-campaign
base: ../../campaigns/quickstart/two-mass-spring.yaml
design: grid
parameters:
  hawser_stiffness: {path: "connections[hawsr].stiffness", values: [934, 1868]}
