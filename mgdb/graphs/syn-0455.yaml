id: syn-0455
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19053779964909584, volume: 0.09863042785858372,
  height: 0.7695551338815096}
- {id: 1, label: LEG_B, length: 0.22776480467386956, volume: 0.2483278479668755, height: 0.3219814241486068}
- {id: 2, label: LOWBODY, length: 0.06583896040554736, volume: 0.1493789149591252,
  height: 0.6286393345216874}
- {id: 3, label: BODY, length: 0.02034176450179469, volume: 0.02250769720777153, height: 0.772875816993464}
- {id: 4, label: HEAD, length: 0.0813325092156855, volume: 0.12113812506635524, height: 0.909502262443439}
- {id: 5, label: LEG_A, length: 0.24943983976119655, volume: 0.26520862087270414,
  height: 0.29460784313725497}
- {id: 6, label: ARM_A, length: 0.16474432179281034, volume: 0.09480836606858478,
  height: 0.8830791575889615}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
