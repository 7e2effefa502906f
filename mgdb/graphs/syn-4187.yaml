id: syn-4187
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 480
nodes:
- {id: 0, label: ARM_A, length: 0.18484254856964866, volume: 0.10537133461222253,
  height: 0.7901894123360853}
- {id: 1, label: BODY, length: 0.09514955483402143, volume: 0.21060564538229654, height: 0.6487158243579122}
- {id: 2, label: HEAD, length: 0.08209504127468258, volume: 0.11592217045765965, height: 0.8934859154929576}
- {id: 3, label: LEG_A, length: 0.230233721633252, volume: 0.23321457933680464, height: 0.2484909456740442}
- {id: 4, label: ARM_B, length: 0.17125721694809548, volume: 0.08947656892299262,
  height: 0.7774647887323943}
- {id: 5, label: LEG_B, length: 0.23642191674029972, volume: 0.24540970128802414,
  height: 0.2880281690140845}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
