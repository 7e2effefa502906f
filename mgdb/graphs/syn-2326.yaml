id: syn-2326
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat+a_pose+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
  left_arm_pose: a_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17191239274095513, volume: 0.1278956859481204, height: 0.5876418663303908}
- {id: 1, label: LEG_B, length: 0.14541931162384727, volume: 0.08891663198779302,
  height: 0.19672131147540986}
- {id: 2, label: LEG_A, length: 0.084652249183051, volume: 0.16021639617145234, height: 0.42917192097519963}
- {id: 3, label: BODY, length: 0.05746300464024646, volume: 0.11499514495769175, height: 0.5974499089253187}
- {id: 4, label: UNLABELED, length: 0.014924508381640368, volume: 0.009363295880149813,
  height: 0.7049180327868853}
- {id: 5, label: HEAD, length: 0.0998319194564182, volume: 0.1350395339159384, height: 0.8606557377049181}
- {id: 6, label: LEG_A, length: 0.2305230978164601, volume: 0.26709668469968095, height: 0.27396248707724113}
- {id: 7, label: ARM_A, length: 0.19527351615738134, volume: 0.09647662643917325,
  height: 0.6650273224043716}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
