id: syn-1641
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l+upper_arm_on_body_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.040876732793846224, volume: 0.00471883602044829,
  height: 0.7432432432432432}
- {id: 1, label: ARM_B, length: 0.1798988591330611, volume: 0.09450779918731157, height: 0.8163006756756757}
- {id: 2, label: LEG_B, length: 0.23744143065922677, volume: 0.22466902608467693,
  height: 0.27634611355541583}
- {id: 3, label: LOWBODY, length: 0.08228677735119784, volume: 0.18259273823567965,
  height: 0.6615615615615615}
- {id: 4, label: BODY, length: 0.018582015224961963, volume: 0.017564556298335303,
  height: 0.777027027027027}
- {id: 5, label: HEAD_UPARM, length: 0.08207523201382655, volume: 0.15650806134486828,
  height: 0.8986486486486486}
- {id: 6, label: LEG_A, length: 0.25795812588218153, volume: 0.2369904312491808, height: 0.2608778991757714}
- {id: 7, label: ARM_A, length: 0.1008808269416981, volume: 0.08244855157949929, height: 0.722972972972973}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 7]
