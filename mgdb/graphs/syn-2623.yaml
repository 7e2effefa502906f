id: syn-2623
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 2
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.13310448917505147, volume: 0.08161993769470403,
  height: 0.8287061288632793}
- {id: 1, label: HEAD_UPARM, length: 0.09100787422211043, volume: 0.1582554517133956,
  height: 0.8973672467648371}
- {id: 2, label: LOWBODY, length: 0.07031024890081243, volume: 0.14974039460020766,
  height: 0.668100975329891}
- {id: 3, label: BODY, length: 0.023578444397166085, volume: 0.025025960539979228,
  height: 0.7670682730923696}
- {id: 4, label: LEG_B, length: 0.266331691693854, volume: 0.2419522326064382, height: 0.26798101496896676}
- {id: 5, label: ARM_A, length: 0.14596348752068514, volume: 0.10446521287642781,
  height: 0.858974358974359}
- {id: 6, label: LEG_A, length: 0.23925349613729083, volume: 0.2313603322949117, height: 0.3421490841414438}
- {id: 7, label: UNLABELED, length: 0.03045026795302952, volume: 0.007580477673935617,
  height: 0.9139414802065403}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
- [5, 7]
