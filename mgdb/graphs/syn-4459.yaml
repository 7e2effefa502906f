id: syn-4459
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.14410623848400214, volume: 0.08213526690836354,
  height: 0.6626420454545453}
- {id: 1, label: HEAD, length: 0.08546922396850591, volume: 0.13614201775221899, height: 0.9062499999999999}
- {id: 2, label: BODY, length: 0.02533089305892784, volume: 0.01762720340042505, height: 0.7890625}
- {id: 3, label: LOWBODY, length: 0.13823806696019125, volume: 0.30178772346543314,
  height: 0.6166666666666667}
- {id: 4, label: LEG_B, length: 0.21559653771775733, volume: 0.18064758094761843,
  height: 0.2199260752688171}
- {id: 5, label: ARM_A, length: 0.16563592148464698, volume: 0.10676334541817725,
  height: 0.66375}
- {id: 6, label: LEG_A, length: 0.22562311832596857, volume: 0.17489686210776345,
  height: 0.2199260752688171}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
