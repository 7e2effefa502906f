id: syn-2597
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2351965857511698, volume: 0.2745518943866051, height: 0.2547751983543932}
- {id: 1, label: LOWBODY, length: 0.06892172753170095, volume: 0.16239132768058387,
  height: 0.5662650602409639}
- {id: 2, label: LEG_A, length: 0.2473918104161291, volume: 0.23580551679725228, height: 0.24497991967871488}
- {id: 3, label: ARM_B, length: 0.14898725416021735, volume: 0.07234088225823762,
  height: 0.853413654618474}
- {id: 4, label: BODY, length: 0.028061204663267055, volume: 0.04067832993452827,
  height: 0.6763052208835341}
- {id: 5, label: ARM_A, length: 0.19924328741700756, volume: 0.10378877321026081,
  height: 0.7767913760304376}
- {id: 6, label: HEAD, length: 0.07219813006050822, volume: 0.11044327573253192, height: 0.794912985274431}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
