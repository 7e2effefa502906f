id: syn-1887
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.1902096977130782, volume: 0.12034785861230597, height: 0.8026143790849675}
- {id: 1, label: LEG_B, length: 0.2480160005291925, volume: 0.23115765850009354, height: 0.4115343915343916}
- {id: 2, label: BODY, length: 0.08462699575567031, volume: 0.19057415373106418, height: 0.7000000000000001}
- {id: 3, label: HEAD_UPARM, length: 0.21182356205199637, volume: 0.21657003927435947,
  height: 0.9475783475783478}
- {id: 4, label: LEG_A, length: 0.26532374395006264, volume: 0.24135028988217694,
  height: 0.2643555555555556}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
