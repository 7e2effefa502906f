id: syn-0716
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_l+knee_raised_r+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_l
  left_arm_pose: knee_raised_r
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18922202386500941, volume: 0.1092276605298608, height: 0.724609375}
- {id: 1, label: LEG_B, length: 0.23441773228031362, volume: 0.22328244274809161,
  height: 0.2777777777777778}
- {id: 2, label: HEAD, length: 0.08069100800900328, volume: 0.12550516389762015, height: 0.8953993055555556}
- {id: 3, label: BODY, length: 0.08774666326963737, volume: 0.21014818140996858, height: 0.6670751633986929}
- {id: 4, label: LEG_A, length: 0.24148904725188122, volume: 0.23888639425235747,
  height: 0.26697530864197516}
- {id: 5, label: ARM_A, length: 0.16643352532415515, volume: 0.09295015716210149,
  height: 0.8222656249999999}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
