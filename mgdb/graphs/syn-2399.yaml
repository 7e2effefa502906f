id: syn-2399
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.2836685730359055, volume: 0.25817748304895316,
  height: 0.9002531645569618}
- {id: 1, label: LEG_B, length: 0.2519789750303947, volume: 0.24342448401758437, height: 0.39853325296363273}
- {id: 2, label: BODY, length: 0.07727879682045548, volume: 0.15572610088667013, height: 0.6585091420534459}
- {id: 3, label: ARM_A, length: 0.1460397246373266, volume: 0.10759257879442664, height: 0.6735232067510548}
- {id: 4, label: LEG_A, length: 0.24103393047591773, volume: 0.2350793532523657, height: 0.2667205314660202}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
