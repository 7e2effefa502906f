id: syn-2543
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.19047535327387125, volume: 0.09783881613967847,
  height: 0.8315681902638422}
- {id: 1, label: LEG_B, length: 0.24257134050516133, volume: 0.2592356009794528, height: 0.24698067632850237}
- {id: 2, label: LOWBODY, length: 0.07014729624461907, volume: 0.18130522729692322,
  height: 0.6199914748508099}
- {id: 3, label: LEG_A, length: 0.24257134050516138, volume: 0.2488022995847972, height: 0.24698067632850237}
- {id: 4, label: BODY, length: 0.015116182942869438, volume: 0.01075268817204301,
  height: 0.7270531400966183}
- {id: 5, label: HEAD, length: 0.07513210972862526, volume: 0.10582348557436387, height: 0.8260869565217391}
- {id: 6, label: ARM_A, length: 0.16398637679969236, volume: 0.0962418822527414, height: 0.676367461430575}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
