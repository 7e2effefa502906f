id: syn-0057
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15900190813121437, volume: 0.07560405300077941,
  height: 0.7999999999999999}
- {id: 1, label: LEG_B, length: 0.2348605822428293, volume: 0.2438035853468433, height: 0.44494773519163766}
- {id: 2, label: BODY, length: 0.03189108457972678, volume: 0.06095089633671082, height: 0.8142857142857143}
- {id: 3, label: HEAD, length: 0.0670828968564176, volume: 0.10709275136399063, height: 0.9285714285714287}
- {id: 4, label: LOWBODY, length: 0.07960951209407148, volume: 0.1738113795791114,
  height: 0.6785714285714286}
- {id: 5, label: LEG_A, length: 0.26047871787694793, volume: 0.24130943102104438,
  height: 0.2798701298701298}
- {id: 6, label: ARM_A, length: 0.16707529821879252, volume: 0.09742790335151987,
  height: 0.791625615763547}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
