id: syn-4405
topology: ARM+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2040
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2040
nodes:
- {id: 0, label: LEG_B, length: 0.2789325891641938, volume: 0.2474400518470512, height: 0.26773648648648646}
- {id: 1, label: LEG_A, length: 0.275352755576204, volume: 0.2221646143875567, height: 0.2793772032902466}
- {id: 2, label: BODY_UPARM, length: 0.10657385260210056, volume: 0.21464679196370706,
  height: 0.7154213036565978}
- {id: 3, label: LOWARM_A, length: 0.08924187203081466, volume: 0.07440051847051199,
  height: 0.6164241164241164}
- {id: 4, label: ARM_A, length: 0.16472251954943637, volume: 0.09617627997407648,
  height: 0.7128378378378378}
- {id: 5, label: HEAD_UPARM, length: 0.08517641107725075, volume: 0.14517174335709657,
  height: 0.9121621621621621}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
