id: syn-2159
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 2
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03187566997902344, volume: 0.0024171009895007176,
  height: 0.7685714285714285}
- {id: 1, label: UNLABELED, length: 0.07169751517145798, volume: 0.008006647027721126,
  height: 0.7142857142857143}
- {id: 2, label: ARM_A, length: 0.1162052733956857, volume: 0.0969106427977944, height: 0.8526785714285715}
- {id: 3, label: LEG_B, length: 0.26703498547400173, volume: 0.24949014276002718,
  height: 0.3001107419712071}
- {id: 4, label: BODY_ARM, length: 0.11509372951588843, volume: 0.25220938137321547,
  height: 0.7280112044817928}
- {id: 5, label: LEG_A, length: 0.31052498820410634, volume: 0.22176901578669084,
  height: 0.28488612836438937}
- {id: 6, label: HEAD_UPARM, length: 0.08756783825983641, volume: 0.1691970692650502,
  height: 0.9214285714285714}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
