id: syn-0880
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.03982411794250898, volume: 0.06272168872739857, height: 0.6721311475409836}
- {id: 1, label: ARM_B, length: 0.19724940765803262, volume: 0.11800328748161605,
  height: 0.7183840749414518}
- {id: 2, label: LEG_B, length: 0.22892166536197692, volume: 0.23695821437840645,
  height: 0.23256187720990035}
- {id: 3, label: LOWBODY, length: 0.056767499956115686, volume: 0.10243100614239986,
  height: 0.5561627200971463}
- {id: 4, label: HEAD_UPARM, length: 0.10060751372245348, volume: 0.16939181590102953,
  height: 0.8606557377049178}
- {id: 5, label: LEG_A, length: 0.23806934574846209, volume: 0.23349770741413617,
  height: 0.23284760170006064}
- {id: 6, label: ARM_A, length: 0.13856044961045022, volume: 0.07699627995501342,
  height: 0.598750975800156}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 5]
- [3, 6]
