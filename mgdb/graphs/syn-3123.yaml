id: syn-3123
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_l+a_pose+rest
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_l
  left_arm_pose: a_pose
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.15898608265204092, volume: 0.10737649447326866,
  height: 0.7557319223985891}
- {id: 1, label: LEG_B, length: 0.24638083629473234, volume: 0.23099481163997293,
  height: 0.27195517030032396}
- {id: 2, label: BODY, length: 0.08178638573388054, volume: 0.19896232799458605, height: 0.6730681298582534}
- {id: 3, label: HEAD, length: 0.07945286438301528, volume: 0.11391833972479135, height: 0.9005083514887436}
- {id: 4, label: LEG_A, length: 0.25635125917327534, volume: 0.24310098503646893,
  height: 0.26724279835390946}
- {id: 5, label: ARM_A, length: 0.17704257176305552, volume: 0.1056470411309121, height: 0.7430555555555556}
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
