id: syn-4662
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 465
nodes:
- {id: 0, label: ARM_B, length: 0.1769043744755165, volume: 0.10696798493408663, height: 0.7617316589557172}
- {id: 1, label: BODY_LEGS, length: 0.14013722036425347, volume: 0.35246704331450096,
  height: 0.5731724233596892}
- {id: 2, label: HEAD, length: 0.08265847426571782, volume: 0.11397363465160075, height: 0.8307997356245869}
- {id: 3, label: LEG_B, length: 0.20467512522363807, volume: 0.16354048964218454,
  height: 0.21300297704792084}
- {id: 4, label: ARM_A, length: 0.21317172410006363, volume: 0.11397363465160075,
  height: 0.8785302156088671}
- {id: 5, label: LEG_A, length: 0.18245308157081055, volume: 0.14907721280602637,
  height: 0.2507093405969811}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
