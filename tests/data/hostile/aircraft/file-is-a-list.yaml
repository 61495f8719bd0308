# Hostile corpus (issue 23): an aircraft file that is a list, not a mapping (pydantic's own words: Input should be a valid dictionary or instance of Aircraft)
- format: flighttest-aircraft/1
- name: twin
