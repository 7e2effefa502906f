id: syn-2628
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM*2/c3
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 2
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16184810374552602, volume: 0.145446790360418, height: 0.7314082278481012}
- {id: 1, label: LEG_B, length: 0.21773663327443277, volume: 0.2033482618895287, height: 0.26160337552742613}
- {id: 2, label: LOWBODY, length: 0.013195139352061236, volume: 0.020046918319471106,
  height: 0.5632911392405062}
- {id: 3, label: BODY, length: 0.050267182583106314, volume: 0.11377692471742377,
  height: 0.7151898734177216}
- {id: 4, label: LOWARM_B, length: 0.028195534034182852, volume: 0.03934740882917467,
  height: 0.6075949367088607}
- {id: 5, label: LOWBODY, length: 0.019659775540074694, volume: 0.03166986564299425,
  height: 0.5443037974683543}
- {id: 6, label: UNLABELED, length: 0.011666973641650123, volume: 0.0077841757304329285,
  height: 0.7988748241912798}
- {id: 7, label: HEAD, length: 0.06747304783902658, volume: 0.11015141821283855, height: 0.9108298171589311}
- {id: 8, label: LOWBODY, length: 0.03936898808814326, volume: 0.028790786948176588,
  height: 0.6361931551804969}
- {id: 9, label: LEG_A, length: 0.20685186511493042, volume: 0.17903604179995736,
  height: 0.2385800770500824}
- {id: 10, label: LOWARM_A, length: 0.04153723178491217, volume: 0.031456600554489234,
  height: 0.5638185654008437}
- {id: 11, label: ARM_A, length: 0.14219952500195351, volume: 0.08914480699509492,
  height: 0.7615306270915175}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 8]
- [5, 9]
- [5, 10]
- [6, 7]
- [6, 11]
- [7, 11]
- [8, 10]
- [8, 11]
- [9, 10]
- [10, 11]
