id: syn-1157
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+squat+walk_r+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: squat
  left_arm_pose: walk_r
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10146922695247777, volume: 0.10669775669373643,
  height: 0.6339181286549707}
- {id: 1, label: LEG_A, length: 0.2662642289428807, volume: 0.26268392699203985, height: 0.247036510194405}
- {id: 2, label: BODY, length: 0.06140974901995345, volume: 0.06456540966471014, height: 0.580542264752791}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.1254949075355668, volume: 0.20342526332716895,
  height: 0.8499025341130605}
- {id: 4, label: LEG_A, length: 0.09164629627027454, volume: 0.16539358366165474,
  height: 0.42007797270955166}
- {id: 5, label: ARM_A, length: 0.18013378390348275, volume: 0.11465787569349521,
  height: 0.5660331384015594}
- {id: 6, label: LEG_B, length: 0.17358180737536386, volume: 0.08257618396719466,
  height: 0.1630409356725146}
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
- [4, 5]
- [4, 6]
- [5, 6]
