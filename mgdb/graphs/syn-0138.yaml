id: syn-0138
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.16797740892952323, volume: 0.10390220968500234,
  height: 0.8540540540540541}
- {id: 1, label: LEG_B, length: 0.24323767376182756, volume: 0.21752076477041213,
  height: 0.2570863546473302}
- {id: 2, label: BODY, length: 0.09140385230675534, volume: 0.2222222222222222, height: 0.6359300476947536}
- {id: 3, label: HEAD, length: 0.08318225255351118, volume: 0.11173797210468578, height: 0.870777027027027}
- {id: 4, label: LEG_A, length: 0.25484955809571624, volume: 0.24917724494593324,
  height: 0.2526439482961221}
- {id: 5, label: ARM_A, length: 0.15934925435266664, volume: 0.09543958627174423,
  height: 0.728108108108108}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
