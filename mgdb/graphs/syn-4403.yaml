id: syn-4403
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1980
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1980
nodes:
- {id: 0, label: LEG_B, length: 0.2697769794121626, volume: 0.232090933121861, height: 0.25711583924349873}
- {id: 1, label: LOWBODY, length: 0.09542761106939701, volume: 0.20816812053925457,
  height: 0.6794771241830065}
- {id: 2, label: LEG_A, length: 0.26887367684913244, volume: 0.24253238170763944,
  height: 0.26398148148148143}
- {id: 3, label: ARM_B, length: 0.1455704190978859, volume: 0.08789320644990749, height: 0.8347474747474749}
- {id: 4, label: BODY, length: 0.016853817987775018, volume: 0.011234469997356597,
  height: 0.8014814814814816}
- {id: 5, label: HEAD, length: 0.07883994291158951, volume: 0.12463653185302671, height: 0.9126984126984126}
- {id: 6, label: ARM_A, length: 0.12465755267205748, volume: 0.09344435633095428,
  height: 0.7352380952380955}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
