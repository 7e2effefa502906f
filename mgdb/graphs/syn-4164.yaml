id: syn-4164
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 750
nodes:
- {id: 0, label: ARM_A, length: 0.13495646356877813, volume: 0.07079762689518784,
  height: 0.8456206679269064}
- {id: 1, label: BODY, length: 0.023142279342210595, volume: 0.03216875411997362,
  height: 0.8611111111111112}
- {id: 2, label: HEAD, length: 0.061988424024054106, volume: 0.10085695451549108,
  height: 0.9463768115942031}
- {id: 3, label: LOWBODY, length: 0.09482359843589157, volume: 0.2427158866183256,
  height: 0.7246376811594204}
- {id: 4, label: ARM_B, length: 0.16055989837355183, volume: 0.09822017139090307,
  height: 0.7383872166480863}
- {id: 5, label: LEG_A, length: 0.22562671753993024, volume: 0.21977587343440996,
  height: 0.44509727118422776}
- {id: 6, label: LEG_B, length: 0.24008373667975805, volume: 0.23150955833882658,
  height: 0.29125067096081575}
- {id: 7, label: UNLABELED, length: 0.01657584473003261, volume: 0.0015820698747528012,
  height: 0.572463768115942}
- {id: 8, label: UNLABELED, length: 0.014998433725021028, volume: 0.001186552406064601,
  height: 0.5652173913043478}
- {id: 9, label: UNLABELED, length: 0.027244603580771787, volume: 0.001186552406064601,
  height: 0.5449275362318841}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [7, 8]
- [8, 9]
