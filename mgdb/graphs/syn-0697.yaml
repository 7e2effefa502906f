id: syn-0697
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19155814887548483, volume: 0.10535635236830457,
  height: 0.7226702508960573}
- {id: 1, label: LEG_B, length: 0.24583064827994058, volume: 0.2450199203187251, height: 0.27789069557362245}
- {id: 2, label: BODY, length: 0.07726162920603959, volume: 0.19477644975652947, height: 0.6669753086419755}
- {id: 3, label: HEAD, length: 0.08548210386541456, volume: 0.12948207171314743, height: 0.8949652777777777}
- {id: 4, label: ARM_A, length: 0.154842576635429, volume: 0.10137228862328465, height: 0.6967592592592593}
- {id: 5, label: LEG_A, length: 0.2450248931376914, volume: 0.22399291722000886, height: 0.260837542087542}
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
