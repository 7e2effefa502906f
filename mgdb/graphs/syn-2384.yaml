id: syn-2384
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.10507189008187102, volume: 0.07954969059867292,
  height: 0.6101651186790505}
- {id: 1, label: BODY, length: 0.07609547670824435, volume: 0.04749123984194438, height: 0.7127851140456181}
- {id: 2, label: ARM_B, length: 0.07713462094216918, volume: 0.06173115634086334,
  height: 0.7852641056422568}
- {id: 3, label: LEG_B, length: 0.2004945782266313, volume: 0.21695370163274436, height: 0.2787493375728669}
- {id: 4, label: LOWBODY, length: 0.06440526390624388, volume: 0.12286587638857825,
  height: 0.6322452057746176}
- {id: 5, label: HEAD, length: 0.08125995054644082, volume: 0.13203608439573547, height: 0.8746498599439778}
- {id: 6, label: ARM_A, length: 0.1429048901414529, volume: 0.10303436964139268, height: 0.6764145658263305}
- {id: 7, label: LEG_A, length: 0.20963561300277642, volume: 0.2325355997912473, height: 0.26052128168340505}
- {id: 8, label: UNLABELED, length: 0.02065138176404566, volume: 0.0015656452695146498,
  height: 0.4791666666666667}
- {id: 9, label: UNLABELED, length: 0.022346334680124518, volume: 0.0022366360993066425,
  height: 0.4803921568627451}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 7]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 8]
- [6, 9]
- [8, 9]
