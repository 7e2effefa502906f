id: syn-2171
topology: ARM*2+BODY_LEGS+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_head~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
  seed: 1
  index: 0
  pose: hands_on_head
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.08854511221828043, volume: 0.08437067773167357,
  height: 0.8343388637506283}
- {id: 1, label: UNLABELED, length: 0.04407969292853777, volume: 0.009390696658659095,
  height: 0.9316239316239314}
- {id: 2, label: UNLABELED, length: 0.03907572525195528, volume: 0.005678095654072942,
  height: 0.9145299145299145}
- {id: 3, label: LOWARM_A, length: 0.03400297441859699, volume: 0.025041857756424257,
  height: 0.9468864468864469}
- {id: 4, label: HEAD, length: 0.06192141341291098, volume: 0.0625318482929315, height: 0.8717948717948718}
- {id: 5, label: UNLABELED, length: 0.013705782883796478, volume: 0.0070612215185266065,
  height: 0.7706552706552707}
- {id: 6, label: ARM_A, length: 0.19473574011846453, volume: 0.14864963237970444,
  height: 0.9072039072039073}
- {id: 7, label: LEG_B, length: 0.21748880428254994, volume: 0.205503385018563, height: 0.24567680381633866}
- {id: 8, label: BODY_LEGS, length: 0.09277736592441123, volume: 0.2766979689888622,
  height: 0.6346153846153846}
- {id: 9, label: LEG_A, length: 0.21366738856049647, volume: 0.17507461600058236,
  height: 0.2336182336182335}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 8]
- [6, 8]
- [7, 8]
- [7, 9]
- [8, 9]
