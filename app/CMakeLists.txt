# One library per concern, each in its own folder; the rosto executable (cli/) on top.
add_subdirectory(playback)
add_subdirectory(audio_output)
add_subdirectory(video_export)
add_subdirectory(presenter)
add_subdirectory(dialogue)
add_subdirectory(kiosk)
add_subdirectory(photo_builder)
add_subdirectory(cli)
