id: syn-1264
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18190209171515348, volume: 0.10662245877323097,
  height: 0.7319086935405537}
- {id: 1, label: LEG_B, length: 0.23020389832032398, volume: 0.22929936305732487,
  height: 0.2746478873239437}
- {id: 2, label: BODY, length: 0.06858026030265885, volume: 0.15740336794346044, height: 0.6700201207243464}
- {id: 3, label: UNLABELED, length: 0.010821164730784554, volume: 0.007765465491667394,
  height: 0.5633802816901409}
- {id: 4, label: HEAD, length: 0.08248928416780632, volume: 0.12634150597679086, height: 0.8934859154929576}
- {id: 5, label: LEG_A, length: 0.23459123804605425, volume: 0.20260012215338977,
  height: 0.26190476190476186}
- {id: 6, label: ARM_A, length: 0.1914120627172186, volume: 0.1699677166041358, height: 0.7221510883482715}
edges:
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 6]
