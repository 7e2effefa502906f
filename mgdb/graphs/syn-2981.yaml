id: syn-2981
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.024551189420296247, volume: 0.0036499068901303536,
  height: 0.45394736842105265}
- {id: 1, label: ARM_B, length: 0.16057865636017563, volume: 0.10182495344506516,
  height: 0.6685672514619883}
- {id: 2, label: UNLABELED, length: 0.015747852987750614, volume: 0.0008193668528864059,
  height: 0.4671052631578948}
- {id: 3, label: LOWBODY, length: 0.0661553844586048, volume: 0.1629050279329609,
  height: 0.6773182957393483}
- {id: 4, label: BODY, length: 0.023492846644526458, volume: 0.025698324022346366,
  height: 0.7929824561403508}
- {id: 5, label: HEAD, length: 0.0665038914618497, volume: 0.1099441340782123, height: 0.8947368421052629}
- {id: 6, label: LEG_B, length: 0.21820205978709037, volume: 0.23180633147113594,
  height: 0.37609649122807015}
- {id: 7, label: ARM_A, length: 0.1774709527297302, volume: 0.08841713221601488, height: 0.945046439628483}
- {id: 8, label: LEG_A, length: 0.24729716614997602, volume: 0.27493482309124767,
  height: 0.26273616734143057}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 7]
- [6, 8]
