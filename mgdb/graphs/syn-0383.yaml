id: syn-0383
topology: ARM+BODY+BODY_LEGS+HEAD+LEG/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together+hands_on_hips+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.2199620747495325, volume: 0.0963227631383058, height: 0.7583170254403132}
- {id: 1, label: BODY, length: 0.12096690203365008, volume: 0.23864820604436507, height: 0.6582552271088681}
- {id: 2, label: HEAD, length: 0.10083810563580474, volume: 0.10123567068631831, height: 0.9031963470319636}
- {id: 3, label: BODY_LEGS, length: 0.29445530142134757, volume: 0.39749888343010276,
  height: 0.2428393524283935}
- {id: 4, label: LEG_A, length: 0.26377761615966516, volume: 0.16629447670090816,
  height: 0.717310087173101}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
