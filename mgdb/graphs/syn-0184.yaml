id: syn-0184
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: BODY_ARM, length: 0.10542093943514208, volume: 0.2585965458223122,
  height: 0.6307692307692307}
- {id: 1, label: LEG_B, length: 0.2952036515347041, volume: 0.2307452932939163, height: 0.24858299595141695}
- {id: 2, label: HEAD_UPARM, length: 0.09950434620710429, volume: 0.16913023183444842,
  height: 0.8769230769230768}
- {id: 3, label: LEG_A, length: 0.2902772162772963, volume: 0.23868056636066595, height: 0.2575091575091575}
- {id: 4, label: ARM_A, length: 0.20959384654575325, volume: 0.10284736268865724,
  height: 0.8097902097902095}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
