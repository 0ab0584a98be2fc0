start_state: 1
