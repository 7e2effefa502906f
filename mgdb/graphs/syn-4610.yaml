id: syn-4610
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2625
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2625
nodes:
- {id: 0, label: ARM_B, length: 0.12990779441112782, volume: 0.1094652644052733, height: 0.7341772151898733}
- {id: 1, label: LEG_B, length: 0.20036226162841564, volume: 0.12398163235076286,
  height: 0.1856540084388186}
- {id: 2, label: HEAD_UPARM, length: 0.11491990455166833, volume: 0.15871722707747002,
  height: 0.8979895755770663}
- {id: 3, label: BODY_LEGS, length: 0.20546555239172223, volume: 0.393201007258184,
  height: 0.5824145909895195}
- {id: 4, label: LEG_A, length: 0.2066745546843412, volume: 0.13168419493408384, height: 0.19000952769838028}
- {id: 5, label: ARM_A, length: 0.14266993233272468, volume: 0.08295067397422604,
  height: 0.737054085155351}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
