id: syn-0194
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17991937405542402, volume: 0.0887952559300874, height: 0.698422090729783}
- {id: 1, label: LEG_B, length: 0.26588315424808634, volume: 0.2375156054931336, height: 0.24858299595141695}
- {id: 2, label: LOWBODY, length: 0.07439411550474886, volume: 0.16354556803995007,
  height: 0.6076923076923078}
- {id: 3, label: HEAD_UPARM, length: 0.08253200439386825, volume: 0.13545568039950065,
  height: 0.8916239316239315}
- {id: 4, label: BODY, length: 0.029002904167608767, volume: 0.03464419475655431,
  height: 0.7394871794871795}
- {id: 5, label: LEG_A, length: 0.2614460270695135, volume: 0.24079275905118605, height: 0.2575091575091575}
- {id: 6, label: ARM_A, length: 0.10682242056075028, volume: 0.09925093632958802,
  height: 0.6700854700854701}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 6]
