id: syn-0034
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15465079065550272, volume: 0.10640257945647168,
  height: 0.7212658668057728}
- {id: 1, label: HEAD, length: 0.08010204204686104, volume: 0.11515430677107323, height: 0.9084507042253522}
- {id: 2, label: LOWBODY, length: 0.07756840458353512, volume: 0.20236450176569934,
  height: 0.6625978090766824}
- {id: 3, label: LEG_B, length: 0.23932903583794224, volume: 0.228005527406725, height: 0.2566510172143974}
- {id: 4, label: BODY, length: 0.018301188852240385, volume: 0.02272378320282512,
  height: 0.7946009389671361}
- {id: 5, label: ARM_A, length: 0.1559983264529224, volume: 0.08060801473975127, height: 0.7856025039123632}
- {id: 6, label: LEG_A, length: 0.24982503841749967, volume: 0.2439735912789805, height: 0.27720870678617143}
- {id: 7, label: UNLABELED, length: 0.024225173153496475, volume: 0.0007676953784738216,
  height: 0.6631455399061033}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
- [5, 7]
