# cd_write_if_changed(PATH TEXT): writes TEXT to PATH only when it differs, so that a generated
# source that did not change does not rebuild what depends on it.
function(cd_write_if_changed path text)
  set(old "")
  if(EXISTS ${path})
    file(READ ${path} old)
  endif()
  if(NOT old STREQUAL text)
    file(WRITE ${path} "${text}")
  endif()
endfunction()
