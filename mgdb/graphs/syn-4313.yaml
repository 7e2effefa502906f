id: syn-4313
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 150
nodes:
- {id: 0, label: LEG_A, length: 0.23487615642586593, volume: 0.1493523316062176, height: 0.23708920187793428}
- {id: 1, label: BODY_LEGS, length: 0.13725256380663048, volume: 0.3243523316062176,
  height: 0.6201654370668455}
- {id: 2, label: LEG_B, length: 0.23659485261952243, volume: 0.16463730569948185,
  height: 0.2331768388106416}
- {id: 3, label: ARM_A, length: 0.14595654516997875, volume: 0.11191709844559584,
  height: 0.7388777107086967}
- {id: 4, label: UNLABELED, length: 0.019494967552543083, volume: 0.00971502590673575,
  height: 0.7871674491392802}
- {id: 5, label: HEAD_UPARM, length: 0.0967593575586656, volume: 0.15841968911917095,
  height: 0.9014084507042256}
- {id: 6, label: ARM_B, length: 0.12906555686679372, volume: 0.08160621761658031,
  height: 0.7086730911786511}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
