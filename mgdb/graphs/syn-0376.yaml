id: syn-0376
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.15350810431850545, volume: 0.0999375390381012, height: 0.7430555555555556}
- {id: 1, label: LEG_B, length: 0.23500240374466447, volume: 0.2175202998126171, height: 0.26422764227642276}
- {id: 2, label: BODY, length: 0.0934307261776834, volume: 0.2175202998126171, height: 0.6604938271604938}
- {id: 3, label: LOWBODY, length: 0.015231597297452932, volume: 0.02248594628357277,
  height: 0.5381944444444444}
- {id: 4, label: HEAD, length: 0.07446745907954157, volume: 0.10415365396627108, height: 0.901851851851852}
- {id: 5, label: ARM_A, length: 0.19737016083686884, volume: 0.14397251717676454,
  height: 0.7129629629629629}
- {id: 6, label: LEG_A, length: 0.23098954854528317, volume: 0.19440974391005622,
  height: 0.2399870801033591}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
