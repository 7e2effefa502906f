id: syn-3271
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.021663860269026905, volume: 0.0005809309418342895,
  height: 0.9907407407407408}
- {id: 1, label: UNLABELED, length: 0.01761939619418744, volume: 0.001888025560961441,
  height: 0.9583333333333331}
- {id: 2, label: UNLABELED, length: 0.01611350417923327, volume: 0.0010166291482100066,
  height: 0.9386574074074073}
- {id: 3, label: ARM_A, length: 0.16663594705555404, volume: 0.09657976907995063,
  height: 0.7640291806958474}
- {id: 4, label: LEG_B, length: 0.22027370827147152, volume: 0.2666473023019389, height: 0.22577519379844954}
- {id: 5, label: BODY, length: 0.059211478845947504, volume: 0.15234913949604242,
  height: 0.5287037037037037}
- {id: 6, label: HEAD_BODY_ARMS, length: 0.2698674333832584, volume: 0.22431195991576502,
  height: 0.7945492662473795}
- {id: 7, label: LEG_A, length: 0.22861467180132086, volume: 0.2566262435552974, height: 0.2196969696969696}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
