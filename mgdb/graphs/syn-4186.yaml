id: syn-4186
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 450
nodes:
- {id: 0, label: LEG_A, length: 0.041776262550131976, volume: 0.014505893019038983,
  height: 0.2996575342465754}
- {id: 1, label: LEG_B, length: 0.14503488759719604, volume: 0.0749902862323533, height: 0.14823874755381602}
- {id: 2, label: LEG_A, length: 0.06494890384695666, volume: 0.10594482579976686,
  height: 0.4041095890410959}
- {id: 3, label: ARM_A, length: 0.18009710044471472, volume: 0.09584250744722185,
  height: 0.7110030932390634}
- {id: 4, label: LEG_B, length: 0.12948200244631253, volume: 0.06333376505633985,
  height: 0.11890410958904109}
- {id: 5, label: LEG_A, length: 0.0806955234014039, volume: 0.12330009066183135, height: 0.37671232876712335}
- {id: 6, label: BODY, length: 0.10915219462811124, volume: 0.33078616759487106, height: 0.6232876712328768}
- {id: 7, label: UNLABELED, length: 0.015076211893306678, volume: 0.008159564823209429,
  height: 0.78234398782344}
- {id: 8, label: HEAD, length: 0.08005060335280396, volume: 0.10529724128998834, height: 0.9035007610350076}
- {id: 9, label: ARM_B, length: 0.15368630983906229, volume: 0.07783965807537882,
  height: 0.7628832354859753}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 6]
- [3, 7]
- [4, 5]
- [5, 6]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
