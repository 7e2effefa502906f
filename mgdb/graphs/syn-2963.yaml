id: syn-2963
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17040308851186478, volume: 0.0956020079418596, height: 0.8278533635676492}
- {id: 1, label: BODY, length: 0.02067158358254244, volume: 0.03199220798681352, height: 0.6340136054421769}
- {id: 2, label: LEG_B, length: 0.23311998158556804, volume: 0.22199745261107365,
  height: 0.23469387755102042}
- {id: 3, label: LOWBODY, length: 0.07992507691204598, volume: 0.184460927549262,
  height: 0.5357142857142857}
- {id: 4, label: HEAD, length: 0.07627609019107631, volume: 0.11478234809320446, height: 0.7395833333333334}
- {id: 5, label: ARM_A, length: 0.18094748768626553, volume: 0.1121600359631378, height: 0.5990396158463386}
- {id: 6, label: LEG_A, length: 0.2386566915306369, volume: 0.239005019854649, height: 0.22918367346938776}
edges:
- [0, 1]
- [0, 4]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
