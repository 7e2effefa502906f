id: syn-4547
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 555
nodes:
- {id: 0, label: BODY_LEGS, length: 0.4359894016830245, volume: 0.6419753086419753,
  height: 0.3757575757575757}
- {id: 1, label: BODY, length: 0.04923036089496037, volume: 0.05469821673525377, height: 0.8079365079365078}
- {id: 2, label: ARM_A, length: 0.2036612769487943, volume: 0.1209705075445816, height: 0.7051587301587302}
- {id: 3, label: ARM_B, length: 0.2177814790018941, volume: 0.07253086419753087, height: 0.7456349206349207}
- {id: 4, label: HEAD, length: 0.09333748147132666, volume: 0.10982510288065843, height: 0.9341269841269841}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
