id: syn-4444
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.16666500486722122, volume: 0.09296252774513644,
  height: 0.7433435181143606}
- {id: 1, label: BODY, length: 0.020931140501024934, volume: 0.013317665491578536,
  height: 0.8143459915611814}
- {id: 2, label: HEAD, length: 0.07107250708207105, volume: 0.09936022979501241, height: 0.9177215189873419}
- {id: 3, label: LOWBODY, length: 0.09089000414731231, volume: 0.2146494320407364,
  height: 0.6837925043435095}
- {id: 4, label: LEG_B, length: 0.24401828092195174, volume: 0.24924924924924927,
  height: 0.2914085645030972}
- {id: 5, label: LEG_A, length: 0.2583424738398, volume: 0.23828176002089047, height: 0.29113924050632906}
- {id: 6, label: ARM_A, length: 0.14808058864061863, volume: 0.09217913565739654,
  height: 0.7443741209563994}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
