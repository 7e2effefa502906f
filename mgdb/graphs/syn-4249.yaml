id: syn-4249
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_B, length: 0.17873504548303776, volume: 0.10759578160459218,
  height: 0.6675925925925926}
- {id: 1, label: HEAD, length: 0.07680557193502369, volume: 0.11667334134294487, height: 0.9087301587301588}
- {id: 2, label: BODY, length: 0.10129437005580291, volume: 0.22987585102122546, height: 0.6738683127572016}
- {id: 3, label: LEG_B, length: 0.21975726016544697, volume: 0.20958483513549592,
  height: 0.2917917917917918}
- {id: 4, label: ARM_A, length: 0.16467342951379338, volume: 0.09384594847149913,
  height: 0.7313034188034188}
- {id: 5, label: LEG_A, length: 0.22093022057041048, volume: 0.22627152583099722,
  height: 0.3041409465020576}
- {id: 6, label: UNLABELED, length: 0.02214513040022525, volume: 0.00987852089173675,
  height: 0.044444444444444446}
- {id: 7, label: UNLABELED, length: 0.015658971876259635, volume: 0.006274195701508477,
  height: 0.02083333333333334}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [3, 7]
- [6, 7]
