id: syn-3924
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2490
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2490
nodes:
- {id: 0, label: LEG_A, length: 0.2486876054575473, volume: 0.22859429181114962, height: 0.303429271279853}
- {id: 1, label: LOWBODY, length: 0.08075599959749567, volume: 0.2128567618031475,
  height: 0.7049476345250993}
- {id: 2, label: LEG_B, length: 0.20637362675192472, volume: 0.2089890637503334, height: 0.4174491392801253}
- {id: 3, label: BODY, length: 0.03000159671519751, volume: 0.05228060816217658, height: 0.8300469483568075}
- {id: 4, label: ARM_B, length: 0.19681435989458915, volume: 0.10776206988530275,
  height: 0.747212441314554}
- {id: 5, label: ARM_A, length: 0.1739624239952677, volume: 0.08002133902373966, height: 0.8411091549295775}
- {id: 6, label: HEAD, length: 0.06340438758797796, volume: 0.10949586556415043, height: 0.9295774647887325}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
