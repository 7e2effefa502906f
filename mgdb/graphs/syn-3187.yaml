id: syn-3187
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.1867937157188249, volume: 0.15888897185096695, height: 0.7085835835835835}
- {id: 1, label: LEG_B, length: 0.22738998778069486, volume: 0.20533114313447326,
  height: 0.24753823591032892}
- {id: 2, label: BODY, length: 0.027224210375142815, volume: 0.03695960576420519,
  height: 0.7252252252252254}
- {id: 3, label: LOWBODY, length: 0.018203641983225605, volume: 0.021503770626446657,
  height: 0.5259009009009008}
- {id: 4, label: LOWBODY, length: 0.04853390568115634, volume: 0.09004703949824537,
  height: 0.6148648648648649}
- {id: 5, label: HEAD, length: 0.07377085688197382, volume: 0.12185470021653104, height: 0.8910969793322733}
- {id: 6, label: LOWBODY, length: 0.053542712635726436, volume: 0.04024490405435676,
  height: 0.6801801801801801}
- {id: 7, label: LEG_A, length: 0.21009784151574135, volume: 0.22780557007391922,
  height: 0.2669669669669671}
- {id: 8, label: ARM_A, length: 0.06614022696107069, volume: 0.08235645486448147,
  height: 0.7609147609147608}
- {id: 9, label: LOWARM_A, length: 0.08830290046644305, volume: 0.015007839916374227,
  height: 0.5860597439544808}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 8]
- [1, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 4]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 8]
- [6, 8]
- [6, 9]
- [8, 9]
