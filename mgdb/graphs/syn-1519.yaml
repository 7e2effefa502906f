id: syn-1519
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19655719494077506, volume: 0.09134938786492669,
  height: 0.8862612612612611}
- {id: 1, label: LEG_B, length: 0.2507034642658714, volume: 0.24808287367146512, height: 0.2608778991757714}
- {id: 2, label: BODY, length: 0.08896160245852493, volume: 0.23166958159558726, height: 0.6826826826826827}
- {id: 3, label: HEAD, length: 0.0717979705386422, volume: 0.10883896138840309, height: 0.9111969111969112}
- {id: 4, label: ARM_A, length: 0.1640763588541367, volume: 0.09646172474101979, height: 0.7612612612612611}
- {id: 5, label: LEG_A, length: 0.22790340894204963, volume: 0.22359747073859818,
  height: 0.27634611355541583}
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
