id: syn-1471
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.01877210124829193, volume: 0.0035456336178594883,
  height: 0.5563380281690141}
- {id: 1, label: UNLABELED, length: 0.01733310160549372, volume: 0.0007879185817465529,
  height: 0.5563380281690141}
- {id: 2, label: ARM_B, length: 0.15457430725765015, volume: 0.09139855548260013,
  height: 0.7258938244853738}
- {id: 3, label: LEG_B, length: 0.2631157826461124, volume: 0.23164806303348656, height: 0.25384867343596457}
- {id: 4, label: LOWBODY, length: 0.08247848513225474, volume: 0.18411030860144453,
  height: 0.6267605633802816}
- {id: 5, label: BODY, length: 0.019208442451497755, volume: 0.019960604070912675,
  height: 0.7535211267605633}
- {id: 6, label: HEAD_UPARM, length: 0.08700595843674996, volume: 0.13998686802363755,
  height: 0.8873239436619719}
- {id: 7, label: LEG_A, length: 0.2543858939953986, volume: 0.23729481286933682, height: 0.2861715749039693}
- {id: 8, label: ARM_A, length: 0.10312592722655077, volume: 0.0912672357189757, height: 0.6805040770941438}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 8]
