id: syn-2922
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10688892503200469, volume: 0.09513917739925218,
  height: 0.724738675958188}
- {id: 1, label: BODY, length: 0.07431612047083724, volume: 0.150498545907769, height: 0.6768292682926829}
- {id: 2, label: UNLABELED, length: 0.011806792699575928, volume: 0.008724553385957623,
  height: 0.7804878048780488}
- {id: 3, label: HEAD_UPARM, length: 0.0891787359826408, volume: 0.1566265060240964,
  height: 0.8963414634146342}
- {id: 4, label: LEG_B, length: 0.2496147267120718, volume: 0.24345658496053182, height: 0.41273712737127366}
- {id: 5, label: LOWBODY, length: 0.013133550752982595, volume: 0.013294557540506855,
  height: 0.573170731707317}
- {id: 6, label: ARM_A, length: 0.19901783773362977, volume: 0.13388034898213544,
  height: 0.7401761517615176}
- {id: 7, label: LEG_A, length: 0.25604331061625724, volume: 0.19837972579975072,
  height: 0.2584887613582018}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
