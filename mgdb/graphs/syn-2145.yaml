id: syn-2145
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.25339996464204523, volume: 0.2599436034431582, height: 0.2301282051282051}
- {id: 1, label: LOWBODY, length: 0.07269884738128593, volume: 0.1603591570198872,
  height: 0.5454822954822953}
- {id: 2, label: LEG_A, length: 0.2279818887521956, volume: 0.22499257940041556, height: 0.2521367521367522}
- {id: 3, label: ARM_B, length: 0.1530125557231745, volume: 0.08674680914217868, height: 0.8505982905982905}
- {id: 4, label: BODY, length: 0.03299530735401294, volume: 0.04111012169783319, height: 0.6675213675213675}
- {id: 5, label: HEAD, length: 0.08061304597109788, volume: 0.1219946571682992, height: 0.7881562881562881}
- {id: 6, label: ARM_A, length: 0.17929839017618787, volume: 0.10485307212822796,
  height: 0.7668729737695253}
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
