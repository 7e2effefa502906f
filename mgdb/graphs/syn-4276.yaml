id: syn-4276
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_B, length: 0.13478497688511812, volume: 0.10189171559034572,
  height: 0.727017543859649}
- {id: 1, label: LEG_B, length: 0.23255516317656816, volume: 0.1521200260926288, height: 0.2153846153846154}
- {id: 2, label: BODY_LEGS, length: 0.13973182641131626, volume: 0.35355512067840833,
  height: 0.6266666666666668}
- {id: 3, label: BODY, length: 0.0225435647899863, volume: 0.03013698630136986, height: 0.8066666666666666}
- {id: 4, label: HEAD, length: 0.0817374119167857, volume: 0.12433137638617091, height: 0.9133333333333331}
- {id: 5, label: LEG_A, length: 0.2128868755059191, volume: 0.1461187214611872, height: 0.24666666666666667}
- {id: 6, label: ARM_A, length: 0.17576018131430635, volume: 0.0918460534898891, height: 0.7540740740740741}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
