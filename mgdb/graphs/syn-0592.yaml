id: syn-0592
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.169953504329757, volume: 0.10475125768585801, height: 0.7627397260273973}
- {id: 1, label: LEG_B, length: 0.2603282329163393, volume: 0.2475125768585802, height: 0.4558414077291458}
- {id: 2, label: BODY, length: 0.035902644127515246, volume: 0.04427054220234768,
  height: 0.773972602739726}
- {id: 3, label: HEAD_UPARM, length: 0.08862725335155286, volume: 0.1514812744550028,
  height: 0.904109589041096}
- {id: 4, label: LOWBODY, length: 0.06825742565231255, volume: 0.12029066517607602,
  height: 0.6636225266362251}
- {id: 5, label: ARM_A, length: 0.08976723680355957, volume: 0.0830631637786473, height: 0.7251141552511415}
- {id: 6, label: LEG_A, length: 0.28716370281896353, volume: 0.24863051984348797,
  height: 0.26900933095096274}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
