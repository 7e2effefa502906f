id: syn-4482
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2355
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2355
nodes:
- {id: 0, label: LEG_A, length: 0.16605463014413857, volume: 0.05806112619318679,
  height: 0.042448841535599545}
- {id: 1, label: LEG_B, length: 0.11477316008536599, volume: 0.06935808739819599,
  height: 0.21232876712328771}
- {id: 2, label: ARM_B, length: 0.123012376320421, volume: 0.0970312636833348, height: 0.7070015220700152}
- {id: 3, label: UNLABELED, length: 0.0424331483504591, volume: 0.003940800420352045,
  height: 0.11872146118721462}
- {id: 4, label: BODY_LEGS, length: 0.18156989627866987, volume: 0.4028373763026535,
  height: 0.5415239726027398}
- {id: 5, label: BODY, length: 0.06806208248939817, volume: 0.03546720378316841, height: 0.7657534246575342}
- {id: 6, label: HEAD_UPARM, length: 0.10541900743772761, volume: 0.19161047377178386,
  height: 0.8896051571313456}
- {id: 7, label: LEG_A, length: 0.098013583634874, volume: 0.06305280672563272, height: 0.232572298325723}
- {id: 8, label: ARM_A, length: 0.10066211525894565, volume: 0.07864086172169192,
  height: 0.7132420091324201}
edges:
- [0, 1]
- [0, 3]
- [0, 7]
- [1, 3]
- [1, 4]
- [1, 7]
- [2, 4]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 8]
