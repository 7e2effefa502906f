id: syn-0265
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17043338160394236, volume: 0.07483974358974359,
  height: 0.7016483516483516}
- {id: 1, label: BODY, length: 0.02084489736535369, volume: 0.025961538461538463,
  height: 0.7615384615384615}
- {id: 2, label: HEAD, length: 0.0749099214852568, volume: 0.10657051282051283, height: 0.892307692307692}
- {id: 3, label: LOWBODY, length: 0.0780279307863439, volume: 0.2080128205128205,
  height: 0.6230769230769231}
- {id: 4, label: LEG_B, length: 0.23943211913512608, volume: 0.240224358974359, height: 0.24858299595141695}
- {id: 5, label: ARM_A, length: 0.1809153359190887, volume: 0.10064102564102564, height: 0.8102564102564102}
- {id: 6, label: LEG_A, length: 0.23543641370488855, volume: 0.24375, height: 0.2575091575091575}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
