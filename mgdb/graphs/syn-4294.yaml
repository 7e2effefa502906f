id: syn-4294
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 180
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.08453551329042445, volume: 0.16910803034266286,
  height: 0.9184531315678857}
- {id: 1, label: ARM_B, length: 0.17532123801131297, volume: 0.09115877583049961,
  height: 0.6564914264179387}
- {id: 2, label: BODY, length: 0.07506442607613108, volume: 0.15851425582003661, height: 0.7478887232985594}
- {id: 3, label: ARM_A, length: 0.1274598449096814, volume: 0.1029296364111954, height: 0.645264116575592}
- {id: 4, label: LEG_A, length: 0.19860438471987174, volume: 0.11797018048652891,
  height: 0.27049180327868855}
- {id: 5, label: LEG_A, length: 0.2764598940665467, volume: 0.25882814543552185, height: 0.32097615499254833}
- {id: 6, label: LEG_B, length: 0.06255469892603169, volume: 0.1014909756735548, height: 0.5910746812386156}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
