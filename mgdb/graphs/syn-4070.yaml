id: syn-4070
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2370
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2370
nodes:
- {id: 0, label: ARM_B, length: 0.1697693885069691, volume: 0.10621141489227667, height: 0.6512820512820513}
- {id: 1, label: LEG_B, length: 0.2065908298633801, volume: 0.12107849313342572, height: 0.16832092638544247}
- {id: 2, label: BODY_LEGS, length: 0.17567932205679127, volume: 0.3920876905631851,
  height: 0.5448717948717949}
- {id: 3, label: BODY, length: 0.019726139079609756, volume: 0.014363109487211792,
  height: 0.7499999999999999}
- {id: 4, label: HEAD_UPARM, length: 0.1114574904922435, volume: 0.17525513418168073,
  height: 0.8846153846153845}
- {id: 5, label: LEG_A, length: 0.20469610909835062, volume: 0.1082272899080257, height: 0.16266025641025647}
- {id: 6, label: ARM_A, length: 0.1120807209026556, volume: 0.08277686783419429, height: 0.6466346153846154}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
