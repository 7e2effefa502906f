id: syn-1508
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1955432819680574, volume: 0.09066451439332797, height: 0.8862612612612611}
- {id: 1, label: LEG_B, length: 0.24941024528805167, volume: 0.24804950228679046,
  height: 0.2608778991757714}
- {id: 2, label: BODY, length: 0.09204145012442252, volume: 0.23392520850147971, height: 0.6826826826826827}
- {id: 3, label: HEAD, length: 0.06864984104023406, volume: 0.10882432068872748, height: 0.9111969111969112}
- {id: 4, label: ARM_A, length: 0.1676273806983526, volume: 0.09496906107075599, height: 0.8509418509418509}
- {id: 5, label: LEG_A, length: 0.22672780088088174, volume: 0.2235673930589185, height: 0.27634611355541583}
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
