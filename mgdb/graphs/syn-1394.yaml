id: syn-1394
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17054864878851733, volume: 0.09274515014615999,
  height: 0.7597597597597597}
- {id: 1, label: LEG_B, length: 0.23501148170278474, volume: 0.2256178580919479, height: 0.27634611355541583}
- {id: 2, label: BODY, length: 0.09284978649855821, volume: 0.23199574807334575, height: 0.6826826826826827}
- {id: 3, label: HEAD, length: 0.07233460092082857, volume: 0.10829125697581717, height: 0.9111969111969112}
- {id: 4, label: ARM_A, length: 0.17393727072016468, volume: 0.10098325803879883,
  height: 0.7630308880308881}
- {id: 5, label: LEG_A, length: 0.25531821136914634, volume: 0.24036672867393036,
  height: 0.2608778991757714}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
