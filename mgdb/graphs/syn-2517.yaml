id: syn-2517
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.17856063149682683, volume: 0.1088071007728212, height: 0.8385185185185186}
- {id: 1, label: LEG_B, length: 0.24158767184401256, volume: 0.2523528961665009, height: 0.23958333333333334}
- {id: 2, label: BODY, length: 0.07558230325682151, volume: 0.15265131226566686, height: 0.5785185185185185}
- {id: 3, label: HEAD, length: 0.09452981689086547, volume: 0.1280128548473487, height: 0.7716049382716049}
- {id: 4, label: LOWARM_A, length: 0.02414745990819797, volume: 0.02570969469737547,
  height: 0.4977777777777777}
- {id: 5, label: ARM_A, length: 0.19273582741541526, volume: 0.158466600351978, height: 0.6412186379928314}
- {id: 6, label: LEG_A, length: 0.19285628918786032, volume: 0.173999540898309, height: 0.3984984984984985}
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
