# expect: desing
# at: 7
# a campaign file with a misspelt key
floatsweep_campaign: 1
name: bad-campaign
base: ../../campaigns/quickstart/two-mass-spring.yaml
desing: grid
parameters:
  hawser_stiffness: {path: "connections[hawser].stiffness", values: [934, 1868]}
