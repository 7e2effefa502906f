id: syn-3964
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3690
nodes:
- {id: 0, label: BODY_LEGS, length: 0.20536947000261097, volume: 0.5016935904116728,
  height: 0.4886363636363636}
- {id: 1, label: BODY_LEGS, length: 0.3278173645528374, volume: 0.16896821261073477,
  height: 0.1291144200626959}
- {id: 2, label: ARM_B, length: 0.17260899775148855, volume: 0.09497133923918709,
  height: 0.8352272727272727}
- {id: 3, label: BODY, length: 0.016643149121759883, volume: 0.011724856696195936,
  height: 0.7045454545454546}
- {id: 4, label: HEAD, length: 0.08301364926692824, volume: 0.11907243355914539, height: 0.7954545454545453}
- {id: 5, label: ARM_A, length: 0.19454736930437516, volume: 0.1035695674830641, height: 0.8338903743315509}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
