id: syn-0046
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17028763894930862, volume: 0.11805014795203238,
  height: 0.8393608074011775}
- {id: 1, label: LEG_B, length: 0.24749524496558348, volume: 0.23454290608939415,
  height: 0.25010162601626024}
- {id: 2, label: BODY, length: 0.09221844115485013, volume: 0.2043295436847843, height: 0.5856368563685639}
- {id: 3, label: HEAD, length: 0.07847675415686296, volume: 0.11166484971188287, height: 0.7796747967479676}
- {id: 4, label: LEG_A, length: 0.2521170791256792, volume: 0.23781342470020247, height: 0.2439969748534695}
- {id: 5, label: ARM_A, length: 0.15940484164771554, volume: 0.09359912786170378,
  height: 0.651219512195122}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
