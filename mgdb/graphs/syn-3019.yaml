id: syn-3019
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 0
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.026589567113168247, volume: 0.002391131077458155,
  height: 0.5297619047619048}
- {id: 1, label: ARM_B, length: 0.1638495108917134, volume: 0.1126729947105282, height: 0.7133896569380442}
- {id: 2, label: UNLABELED, length: 0.01580677436664739, volume: 0.0007245851749873197,
  height: 0.5684523809523809}
- {id: 3, label: LEG_B, length: 0.22983426239343005, volume: 0.23947540033330916,
  height: 0.26353874883286643}
- {id: 4, label: LOWBODY, length: 0.0732518626956154, volume: 0.19505832910658644,
  height: 0.6552287581699346}
- {id: 5, label: LEG_A, length: 0.2420996751416035, volume: 0.22447648721107163, height: 0.26563958916900093}
- {id: 6, label: BODY, length: 0.047095722427245225, volume: 0.0666618360988334, height: 0.8090828924162258}
- {id: 7, label: HEAD, length: 0.057645513222203695, volume: 0.10216650967321207,
  height: 0.9065934065934066}
- {id: 8, label: ARM_A, length: 0.14382711174837298, volume: 0.05637272661401347,
  height: 0.9492063492063494}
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
- [6, 7]
- [6, 8]
- [7, 8]
